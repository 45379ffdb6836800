within LandingGear.Hydraulic.Components;
model Volume "Compressible oil volume with optional entrained air"
  parameter LandingGear.Hydraulic.OilProperties oil "oil properties";
  parameter LandingGear.Units.Volume V = 1e-4 "volume of the chamber";
  parameter Real x_air(unit="1", min=0, max=1) = 0 "entrained (undissolved) air volume fraction at p_atm";
  parameter LandingGear.Units.PolytropicExponent n_air = 1.0 "polytropic exponent of the air bubbles (1 = isothermal)";
  parameter LandingGear.Units.AbsolutePressure p_atm = 101325 "pressure at which x_air is given";
  parameter LandingGear.Units.AbsolutePressure p_start = 101325 "initial pressure";
  parameter Boolean fixInitialPressure = true "= false if the port pressure is imposed from outside (e.g. a pressure source connected directly)"
    annotation (Evaluate=true, choices(checkBox=true));
  LandingGear.Hydraulic.Interfaces.Port_a port "hydraulic port (any number of connections)"
    annotation (Placement(transformation(extent={{-10,-110},{10,-90}})));
  LandingGear.Units.Pressure p "pressure in the volume";
  LandingGear.Units.BulkModulus beta_eff "effective bulk modulus of the oil-air mixture";
  LandingGear.Units.VolumeFlowRate q "net flow into the volume";
protected
  Real X(unit="1") "air-to-oil volume ratio at pressure p";
  LandingGear.Units.AbsolutePressure p_c "pressure clipped to >= 1 kPa for the air law";
initial equation
  assert(V > 0, getInstanceName() + ": V must be > 0, got " + String(V));
  assert(x_air >= 0 and x_air < 1, getInstanceName() + ": x_air must be in [0, 1), got " + String(x_air));
  if fixInitialPressure then
    p = p_start;
  end if;
equation
  port.p = p;
  q = port.q;
  p_c = noEvent(max(p, 1000));
  X = x_air/(1 - x_air)*(p_atm/p_c)^(1/n_air);
  beta_eff = (1 + X)/(1/oil.beta + X/(n_air*p_c));
  der(p) = beta_eff/V*q;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Rectangle(extent={{-80,60},{80,-80}}, lineColor={0,0,255}, fillColor={170,213,255}, fillPattern=FillPattern.Solid, radius=15),
      Line(points={{0,-80},{0,-90}}, color={0,0,255}),
      Text(extent={{-70,30},{70,-30}}, textString="V=%V"),
      Text(extent={{-150,110},{150,70}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Lumped compressible volume (the C element of a hydraulic bond graph;
seed: anti-skid Amesim model, brake line volumes):</p>
<pre>  der(p) = beta_eff/V * q,      q = sum of the flows into the port</pre>
<p>With entrained air (volume fraction <code>x_air</code> at <code>p_atm</code>, bubbles compressed
polytropically with exponent <code>n_air</code>) the effective bulk modulus depends on pressure:</p>
<pre>  X = x_air/(1 - x_air) * (p_atm/p)^(1/n_air)          (air/oil volume ratio at p)
  beta_eff = (1 + X) / (1/beta + X/(n_air*p))</pre>
<p>which is <code>beta</code> when <code>x_air = 0</code> and falls steeply at low pressure. Port
pressures are absolute. Connect any number of components to the single port: their flows sum.
Initialisation fails if <code>V &le; 0</code>.</p></html>"));
end Volume;
