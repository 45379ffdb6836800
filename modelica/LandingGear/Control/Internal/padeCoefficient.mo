within LandingGear.Control.Internal;
function padeCoefficient "Coefficient of s^k in the diagonal Pade approximation of exp(-s*T) of order n (0 for k > n)"
  extends LandingGear.Icons.Function;
  input Integer n "order";
  input Integer k "power of s";
  input Real T "delay [s]";
  input Boolean numerator "= true: numerator Q(-sT), false: denominator Q(sT)";
  output Real c "coefficient of s^k";
protected
  Real q "(2n-k)! n! / ((2n)! k! (n-k)!)";
algorithm
  q := 1;
  for j in 1:min(k, n) loop
    q := q*(n - j + 1)/((2*n - j + 1)*j);
  end for;
  c := if k > n then 0 else q*T^k;
  if numerator and mod(k, 2) == 1 then
    c := -c;
  end if;
  annotation (Documentation(info="<html><p>Returns <code>(+/-) q_k T^k</code> with
<code>q_k = (2n-k)! n!/((2n)! k! (n-k)!)</code>, computed as the product
<code>q_k = prod_{j=1..k} (n-j+1)/((2n-j+1) j)</code> (the coefficient is 0 for k &gt; n); the odd powers of
the numerator change sign. Order 1: 1 -/+ sT/2; order 2: 1 -/+ sT/2 + (sT)^2/12.</p></html>"));
end padeCoefficient;
