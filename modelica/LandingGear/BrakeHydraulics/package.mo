within LandingGear;
package BrakeHydraulics "Brake hydraulic systems: supply, servo valve, lines, brake actuator"
  extends LandingGear.Icons.Package;
  annotation (Icon(coordinateSystem(preserveAspectRatio=false, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-80,40},{0,-40}}, lineColor={0,0,0}, fillColor={160,160,164}, fillPattern=FillPattern.Solid), Rectangle(extent={{-74,34},{-30,-34}}, lineColor={0,0,0}, fillColor={0,128,255}, fillPattern=FillPattern.Solid), Rectangle(extent={{-30,34},{-18,-34}}, lineColor={0,0,0}, fillColor={96,96,96}, fillPattern=FillPattern.Solid), Rectangle(extent={{-18,8},{30,-8}}, lineColor={0,0,0}, fillColor={210,210,210}, fillPattern=FillPattern.Solid), Rectangle(extent={{30,70},{46,-70}}, lineColor={0,0,0}, fillColor={255,128,0}, fillPattern=FillPattern.Solid), Rectangle(extent={{54,60},{70,-60}}, lineColor={0,0,0}, fillColor={128,128,128}, fillPattern=FillPattern.Solid)}),
    Documentation(info="<html>
<p>Brake hydraulics of seed 001 &sect;2 and &sect;4 and seed 002 eq. 19-22 (3000 psi supply and return
come from <code>Hydraulic.Sources.PressureSource</code> and <code>Hydraulic.Sources.Tank</code>):</p>
<ul>
<li><a href=\"modelica://LandingGear.BrakeHydraulics.ServoValve\">ServoValve</a>: 3-way
pressure servo valve with second-order spool dynamics;</li>
<li><a href=\"modelica://LandingGear.BrakeHydraulics.Line\">Line</a>: line loss and
compressibility (first-order lag of seed 002 eq. 20);</li>
<li><a href=\"modelica://LandingGear.BrakeHydraulics.Actuator\">Actuator</a>: pistons with
return spring, 1 mm running clearance and disc-stack contact;</li>
<li><a href=\"modelica://LandingGear.BrakeHydraulics.TransferFunctionBrakeLine\">TransferFunctionBrakeLine</a>:
the causal reduced form of seed 002 eq. 19-20, servo valve and line as transfer functions from the
pressure command to the brake pressure (braking-law studies);</li>
<li><a href=\"modelica://LandingGear.BrakeHydraulics.AntiSkidBrakeChannel\">AntiSkidBrakeChannel</a>:
one braked wheel with its anti-skid loop (controller, valve, line, actuator, brake, heat sink,
tyre), and its bond-graph drawing
<a href=\"modelica://LandingGear.BrakeHydraulics.BondGraphBrakeChannel\">BondGraphBrakeChannel</a>
with the valve land element <a href=\"modelica://LandingGear.BrakeHydraulics.BondGraphOrifice\">BondGraphOrifice</a>.</li>
</ul>
</html>"));
end BrakeHydraulics;
