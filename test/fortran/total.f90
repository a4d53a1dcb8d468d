! Any base, any exponent, built with -fast-specular-policy=total (the cost
! model off: at SSE2 this loop's total form is left to libm): every
! result is the total form's (fastpowf_total), IEEE special cases included.
subroutine shade_row_total(n, x, s, y) bind(C, name="fortran_shade_row_total")
  use iso_c_binding
  integer(c_int), value :: n
  real(c_float), intent(in) :: x(n), s(n)
  real(c_float), intent(out) :: y(n)
  integer :: i
  do i = 1, n
    y(i) = x(i)**s(i)
  end do
end subroutine
