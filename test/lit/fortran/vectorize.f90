! flang loads the plugin as clang does: a clamped specular loop is replaced
! (one remark; flang keeps only the last -Rpass) and vectorized with the
! sequence. FASTPOW_OPTIONS carries the same words as -mllvm, for hosts
! that parse their LLVM options before loading plugins, and a bad word
! stops the compiler with LLVM's own line for it.
! RUN: %flang-fastpow -O3 -mllvm -fast-specular -Rpass=fastpow -S -emit-llvm -o %t.ll %s 2>&1 | FileCheck %s --check-prefix=REMARK
! RUN: FileCheck %s < %t.ll
! RUN: env FASTPOW_OPTIONS="-fast-specular -fast-specular-variant=poly3" %flang-fastpow -O3 -Rpass=fastpow -S -o /dev/null %s 2>&1 | FileCheck %s --check-prefix=ENV
! RUN: not env FASTPOW_OPTIONS="-fast-specular -fast-specular-variant=bogus" %flang-fastpow -O3 -S -o /dev/null %s 2>&1 | FileCheck %s --check-prefix=BAD
! RUN: %flang-fastpow -O3 -S -emit-llvm -o - %s | FileCheck %s --check-prefix=PLAIN
! REQUIRES: flang, x86_64

! REMARK: vectorize.f90:[[@LINE+16]]:{{[0-9]+}}: remark: replaced 'llvm.pow.f32' (lowering guarded-inline-fmul, run-time exponent
! CHECK-LABEL: define {{.*}}@fortran_row(
! CHECK: vector.body:
! CHECK-NOT: call {{.*}}@powf
! CHECK: fptosi <4 x float>
! PLAIN: call {{.*}}@llvm.pow.f32
! BAD: fastpow (FASTPOW_OPTIONS): for the --fast-specular-variant option: Cannot find option named 'bogus'!
! ENV: remark: replaced 'llvm.pow.f32' (lowering guarded-inline-poly3
subroutine row(n, x, s, y) bind(C, name="fortran_row")
  use iso_c_binding
  integer(c_int), value :: n
  real(c_float), value :: s
  real(c_float), intent(in) :: x(n)
  real(c_float), intent(out) :: y(n)
  integer :: i
  do i = 1, n
    y(i) = max(0.0, min(1.0, x(i)))**s
  end do
end subroutine
