! A Fortran renderer's specular loops, built by flang with the plugin and
! -fast-specular (test/fortran/CMakeLists.txt), the cost model on: the clamp
! proves the base in [0, 1], and each loop is vectorized with the sequence.
! check.c compares every result with the runtime's.
subroutine shade_row(n, x, s, y) bind(C, name="fortran_shade_row")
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

subroutine shade_row_const(n, x, y) bind(C, name="fortran_shade_row_const")
  use iso_c_binding
  integer(c_int), value :: n
  real(c_float), intent(in) :: x(n)
  real(c_float), intent(out) :: y(n)
  integer :: i
  do i = 1, n
    y(i) = max(0.0, min(1.0, x(i)))**10.5
  end do
end subroutine

subroutine shade_row_per_element(n, x, s, y) bind(C, name="fortran_shade_row_per_element")
  use iso_c_binding
  integer(c_int), value :: n
  real(c_float), intent(in) :: x(n), s(n)
  real(c_float), intent(out) :: y(n)
  integer :: i
  do i = 1, n
    y(i) = max(0.0, x(i))**s(i)
  end do
end subroutine
