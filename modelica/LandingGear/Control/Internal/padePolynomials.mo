within LandingGear.Control.Internal;
function padePolynomials "Coefficients of s^0..s^4 of the denominator (row 1) and numerator (row 2) of the diagonal Pade approximation of exp(-s*T) of order n"
  extends LandingGear.Icons.Function;
  input Integer n "order (1..4)";
  input Real T "delay [s]";
  output Real c[2, 5] "c[1, k+1]: s^k of Q(sT); c[2, k+1]: s^k of Q(-sT) (0 for k > n)";
protected
  Real q1 "(2n-k)! n! / ((2n)! k! (n-k)!) for k = 1 (0 for k > n)";
  Real q2 "... k = 2";
  Real q3 "... k = 3";
  Real q4 "... k = 4";
algorithm
  q1 := if n >= 1 then n/(2*n) else 0;
  q2 := if n >= 2 then q1*(n - 1)/((2*n - 1)*2) else 0;
  q3 := if n >= 3 then q2*(n - 2)/((2*n - 2)*3) else 0;
  q4 := if n >= 4 then q3*(n - 3)/((2*n - 3)*4) else 0;
  c := {{1, q1*T, q2*T^2, q3*T^3, q4*T^4}, {1, -q1*T, q2*T^2, -q3*T^3, q4*T^4}};
  annotation (Documentation(info="<html><p>Both polynomials of the diagonal Pade approximation in one
call, <code>exp(-sT) ~ Q(-sT)/Q(sT)</code> with <code>Q(z) = sum_k (2n-k)! n! / ((2n)! k! (n-k)!) z^k</code>,
the coefficient of <code>z^k</code> obtained from the one of <code>z^(k-1)</code> by the factor
<code>(n-k+1)/((2n-k+1) k)</code>. One call and no loop: rumoca 0.10.2 specialises a function per
call site with its constant arguments folded in, and an FMU call site cannot tell such copies
apart (the former five calls of <code>padeCoefficient</code> per polynomial).</p></html>"));
end padePolynomials;
