within LandingGear.Control.Internal;
function padeCoefficients "Coefficients of the diagonal Pade approximation of exp(-s*T), highest power first"
  extends LandingGear.Icons.Function;
  input Integer n "order";
  input Real T "delay [s]";
  input Boolean numerator "= true: numerator Q(-sT), false: denominator Q(sT)";
  output Real c[n + 1] "coefficients, highest power of s first";
protected
  Real q;
algorithm
  for k in 0:n loop
    q := 1;
    // q = (2n-k)! n! / ((2n)! k! (n-k)!) computed as products to stay exact
    for j in 1:k loop
      q := q*(n - j + 1)/((2*n - j + 1)*j);
    end for;
    c[n + 1 - k] := q*T^k*(if numerator and mod(k, 2) == 1 then -1 else 1);
  end for;
  annotation (Documentation(info="<html><p>Returns <code>c</code> with
<code>c[n+1-k] = (+/-) q_k T^k</code>, <code>q_k = (2n-k)! n!/((2n)! k! (n-k)!)</code>; the odd powers
of the numerator change sign.</p></html>"));
end padeCoefficients;
