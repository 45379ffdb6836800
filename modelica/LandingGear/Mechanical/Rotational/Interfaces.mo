within LandingGear.Mechanical.Rotational;
package Interfaces "Rotational flange (angle, torque) and partial models"
  extends LandingGear.Icons.InterfacesPackage;

  connector Flange "Rotational flange: angle phi and cut torque tau (positive into the component)"
    LandingGear.Units.Angle phi "absolute rotation angle of the flange";
    flow LandingGear.Units.Torque tau "cut torque acting on the component";
    annotation (defaultComponentName="flange",
      Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
        graphics={Ellipse(extent={{-100,100},{100,-100}}, lineColor={0,0,0}, fillColor={95,95,95},
        fillPattern=FillPattern.Solid)}),
      Documentation(info="<html><p>Rotational flange. Effort: angle <code>phi</code> [rad];
flow: torque <code>tau</code> [N.m] acting on the component. Power tau&middot;der(phi).</p></html>"));
  end Flange;

  connector Flange_a "Rotational flange drawn filled (left)"
    extends Flange;
    annotation (defaultComponentName="flange_a",
      Icon(graphics={Ellipse(extent={{-100,100},{100,-100}}, lineColor={0,0,0}, fillColor={95,95,95},
        fillPattern=FillPattern.Solid)}),
      Documentation(info="<html><p>Rotational flange drawn filled.</p></html>"));
  end Flange_a;

  connector Flange_b "Rotational flange drawn hollow (right)"
    extends Flange;
    annotation (defaultComponentName="flange_b",
      Icon(graphics={Ellipse(extent={{-100,100},{100,-100}}, lineColor={0,0,0}, fillColor={255,255,255},
        fillPattern=FillPattern.Solid)}),
      Documentation(info="<html><p>Rotational flange drawn hollow.</p></html>"));
  end Flange_b;

  partial model PartialTwoFlanges "Two flanges"
    Flange_a flange_a "left flange" annotation (Placement(transformation(extent={{-110,-10},{-90,10}})));
    Flange_b flange_b "right flange" annotation (Placement(transformation(extent={{90,-10},{110,10}})));
    annotation (Documentation(info="<html><p>Component with two rotational flanges.</p></html>"));
  end PartialTwoFlanges;

  partial model PartialCompliant "Massless compliant element: equal and opposite torques"
    extends PartialTwoFlanges;
    LandingGear.Units.Angle phi_rel "relative angle flange_b.phi - flange_a.phi";
    LandingGear.Units.Torque tau "torque transmitted, acting on flange_b";
  equation
    phi_rel = flange_b.phi - flange_a.phi;
    flange_b.tau = tau;
    flange_a.tau = -tau;
    annotation (Documentation(info="<html><p>Base of rotational springs, dampers, clutches and brakes:
no inertia, so the torques at the flanges are equal and opposite.</p></html>"));
  end PartialCompliant;

  partial model PartialCompliantWithRelativeStates "Compliant element with relative angle and speed"
    extends PartialCompliant;
    LandingGear.Units.AngularVelocity w_rel "relative angular velocity der(phi_rel)";
  equation
    w_rel = der(phi_rel);
    annotation (Documentation(info="<html><p>Compliant element that also needs the relative speed.</p></html>"));
  end PartialCompliantWithRelativeStates;

  partial model PartialRigid "Rigid rotating body between two flanges"
    extends PartialTwoFlanges;
    LandingGear.Units.Angle phi "absolute rotation angle of the body";
  equation
    flange_a.phi = phi;
    flange_b.phi = phi;
    annotation (Documentation(info="<html><p>Base of inertias: both flanges turn with the body.</p></html>"));
  end PartialRigid;

  partial model PartialOneFlange "One flange"
    Flange_b flange "flange" annotation (Placement(transformation(extent={{90,-10},{110,10}})));
    annotation (Documentation(info="<html><p>Component with one rotational flange.</p></html>"));
  end PartialOneFlange;

  annotation (Documentation(info="<html><p>Rotational connector and partial models.</p></html>"));
end Interfaces;
