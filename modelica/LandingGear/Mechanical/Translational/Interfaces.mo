within LandingGear.Mechanical.Translational;
package Interfaces "Translational flange (position, force) and partial models"
  extends LandingGear.Icons.InterfacesPackage;

  connector Flange "Translational flange: position s and cut force f (positive into the component)"
    LandingGear.Units.Position s "absolute position of the flange";
    flow LandingGear.Units.Force f "cut force acting on the component, positive along +s";
    annotation (defaultComponentName="flange",
      Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
        graphics={Rectangle(extent={{-100,100},{100,-100}}, lineColor={0,127,0}, fillColor={0,127,0},
        fillPattern=FillPattern.Solid)}),
      Documentation(info="<html><p>Translational flange. Effort: position <code>s</code> [m];
flow: force <code>f</code> [N] acting on the component. Power f&middot;der(s).</p></html>"));
  end Flange;

  connector Flange_a "Translational flange drawn filled (left)"
    extends Flange;
    annotation (defaultComponentName="flange_a",
      Icon(graphics={Rectangle(extent={{-100,100},{100,-100}}, lineColor={0,127,0}, fillColor={0,127,0},
        fillPattern=FillPattern.Solid)}),
      Documentation(info="<html><p>Translational flange drawn filled.</p></html>"));
  end Flange_a;

  connector Flange_b "Translational flange drawn hollow (right)"
    extends Flange;
    annotation (defaultComponentName="flange_b",
      Icon(graphics={Rectangle(extent={{-100,100},{100,-100}}, lineColor={0,127,0}, fillColor={255,255,255},
        fillPattern=FillPattern.Solid)}),
      Documentation(info="<html><p>Translational flange drawn hollow.</p></html>"));
  end Flange_b;

  partial model PartialTwoFlanges "Two flanges"
    Flange_a flange_a "left flange" annotation (Placement(transformation(extent={{-110,-10},{-90,10}})));
    Flange_b flange_b "right flange" annotation (Placement(transformation(extent={{90,-10},{110,10}})));
    annotation (Documentation(info="<html><p>Component with two translational flanges.</p></html>"));
  end PartialTwoFlanges;

  partial model PartialCompliant "Massless compliant element: equal and opposite forces"
    extends PartialTwoFlanges;
    LandingGear.Units.Length s_rel "relative position flange_b.s - flange_a.s";
    LandingGear.Units.Force f "force transmitted (tension positive), acting on flange_b";
  equation
    s_rel = flange_b.s - flange_a.s;
    flange_b.f = f;
    flange_a.f = -f;
    annotation (Documentation(info="<html><p>Base of springs, dampers and contacts: the element has
no mass, so the forces at its flanges are equal and opposite. <code>f</code> acts on
<code>flange_b</code> and is positive in tension.</p></html>"));
  end PartialCompliant;

  partial model PartialCompliantWithRelativeStates "Compliant element with relative position and speed"
    extends PartialCompliant;
    LandingGear.Units.Velocity v_rel "relative speed der(s_rel)";
  equation
    v_rel = der(s_rel);
    annotation (Documentation(info="<html><p>Compliant element that also needs the relative speed.</p></html>"));
  end PartialCompliantWithRelativeStates;

  partial model PartialRigid "Rigid body of length L between two flanges"
    extends PartialTwoFlanges;
    parameter LandingGear.Units.Length L(min=0) = 0 "length of the body";
    LandingGear.Units.Position s "position of the centre of the body";
  equation
    flange_a.s = s - L/2;
    flange_b.s = s + L/2;
    annotation (Documentation(info="<html><p>Base of masses and rigid elements: both flanges move
with the body; <code>flange_a.s = s - L/2</code>, <code>flange_b.s = s + L/2</code>.</p></html>"));
  end PartialRigid;

  partial model PartialOneFlange "One flange"
    Flange_b flange "flange" annotation (Placement(transformation(extent={{90,-10},{110,10}})));
    annotation (Documentation(info="<html><p>Component with one translational flange (sources,
fixed points, sensors).</p></html>"));
  end PartialOneFlange;

  annotation (Documentation(info="<html><p>Translational connector and partial models. Sign
convention: a positive flange force acts on the component in the +s direction.</p></html>"));
end Interfaces;
