# The pass plugin: a loadable module, resolved against the opt/clang that
# loads it, so it links no LLVM library itself.
add_library(Fastpow MODULE
  BaseRange.cpp
  CallCost.cpp
  ColdCalls.cpp
  DeclaredDefinitions.cpp
  DeclaredVariants.cpp
  FastpowPass.cpp
  Finalize.cpp
  FunctionOptIn.cpp
  GPULibrary.cpp
  LoopChoice.cpp
  LoopShape.cpp
  Lowering.cpp
  Marks.cpp
  Options.cpp
  Placement.cpp
  Plan.cpp
  Planner.cpp
  Plugin.cpp
  PowCall.cpp
  SharedSequences.cpp
  VectorABI.cpp
  VectorVariants.cpp
  XFastpowInsn.cpp
)
target_include_directories(Fastpow SYSTEM PRIVATE ${LLVM_INCLUDE_DIRS})
separate_arguments(FASTPOW_LLVM_DEFINITIONS NATIVE_COMMAND ${LLVM_DEFINITIONS})
target_compile_definitions(Fastpow PRIVATE ${FASTPOW_LLVM_DEFINITIONS})
# Without RTTI whatever LLVM was built with: a plugin that references LLVM's
# type info (Debian's LLVM has it) fails to load into hosts whose LLVM has
# none, such as rustc's.
target_compile_options(Fastpow PRIVATE -fno-rtti)
target_compile_options(Fastpow PRIVATE -Wall -Wextra -Wno-unused-parameter)
if(FASTPOW_SANITIZE)
  # vptr checks need RTTI, which the plugin is built without.
  target_compile_options(Fastpow PRIVATE -fno-sanitize=vptr)
endif()
set_target_properties(Fastpow PROPERTIES PREFIX "lib" OUTPUT_NAME "Fastpow")

# How clang loads the plugin. Before clang 22, -mllvm is parsed before
# -fpass-plugin plugins load, so the plugin's own options need -Xclang -load.
set(FASTPOW_CLANG_PLUGIN_FLAGS -fpass-plugin=$<TARGET_FILE:Fastpow>)
if(LLVM_VERSION_MAJOR VERSION_LESS 22)
  list(PREPEND FASTPOW_CLANG_PLUGIN_FLAGS -Xclang -load -Xclang $<TARGET_FILE:Fastpow>)
endif()
set(FASTPOW_CLANG_PLUGIN_FLAGS ${FASTPOW_CLANG_PLUGIN_FLAGS} PARENT_SCOPE)
