//===- lib/XFastpowInsn.cpp - Emitting the Fastpow instruction -------------===//

#include "XFastpowInsn.h"

#include "fastpow/XFastpow.h"

#include "llvm/IR/InlineAsm.h"
#include "llvm/IR/Module.h"
#include "llvm/Support/FormatVariadic.h"
#include "llvm/Transforms/Utils/ModuleUtils.h"

using namespace llvm;

namespace fastpow {

static constexpr const char *ReferenceName = "fastpow.xfastpow.runtime";

/// A private pointer to the runtime's symbol, kept by llvm.compiler.used:
/// the object file then needs it from the linker.
void referenceEmulation(Module &M) {
  if (M.getNamedGlobal(ReferenceName))
    return;
  Type *Ptr = PointerType::getUnqual(M.getContext());
  auto *Symbol = M.getOrInsertGlobal(EmulationSymbol, Type::getInt8Ty(M.getContext()));
  auto *Reference = new GlobalVariable(M, Ptr, /*isConstant=*/true, GlobalValue::PrivateLinkage,
                                       cast<Constant>(Symbol), ReferenceName);
  appendToCompilerUsed(M, {Reference});
}

/// `.insn r opcode, funct3, funct7, rd, rs1, rs2`, formatted once: the
/// cost model asks isXFastpow of every instruction it costs.
static const std::string &asmText(bool Wide) {
  auto Text = [](uint32_t Funct3) {
    return formatv(".insn r {0}, {1}, {2}, $0, $1, $2", xfastpow::Opcode, Funct3,
                   xfastpow::Funct7)
        .str();
  };
  static const std::string Paper = Text(xfastpow::Funct3Paper),
                           Wide16 = Text(xfastpow::Funct3Wide);
  return Wide ? Wide16 : Paper;
}

Value *emitXFastpow(IRBuilderBase &B, Value *Bits, Value *Fixed, bool Wide) {
  Type *Word = B.getInt32Ty();
  auto *Ty = FunctionType::get(Word, {Word, Word}, /*isVarArg=*/false);
  auto *Insn = InlineAsm::get(Ty, asmText(Wide), "=r,r,r", /*hasSideEffects=*/false);
  CallInst *CI = B.CreateCall(Ty, Insn, {Bits, Fixed}, "fastpow.insn");
  CI->setDoesNotAccessMemory();
  CI->setDoesNotThrow();
  CI->addFnAttr(Attribute::WillReturn);
  return CI;
}

bool dropUnusedEmulationReference(Module &M) {
  GlobalVariable *Reference = M.getNamedGlobal(ReferenceName);
  if (!Reference)
    return false;
  for (Function &F : M)
    for (BasicBlock &BB : F)
      for (Instruction &I : BB)
        if (isXFastpow(I))
          return false;
  removeFromUsedLists(M, [&](Constant *C) { return C == Reference; });
  Reference->eraseFromParent();
  if (GlobalVariable *Symbol = M.getNamedGlobal(EmulationSymbol); Symbol && Symbol->use_empty())
    Symbol->eraseFromParent();
  return true;
}

bool isXFastpow(const Instruction &I) {
  auto *CI = dyn_cast<CallInst>(&I);
  if (!CI || !CI->isInlineAsm())
    return false;
  StringRef Text = cast<InlineAsm>(CI->getCalledOperand())->getAsmString();
  return Text == asmText(false) || Text == asmText(true);
}

} // namespace fastpow
