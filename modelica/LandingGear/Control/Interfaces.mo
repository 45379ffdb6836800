within LandingGear.Control;
package Interfaces "Causal signal connectors and partial blocks"
  extends LandingGear.Icons.InterfacesPackage;

  connector RealInput = input Real "Real input signal"
    annotation (defaultComponentName="u",
      Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
        graphics={Polygon(points={{-100,100},{100,0},{-100,-100},{-100,100}}, lineColor={0,0,127},
        fillColor={0,0,127}, fillPattern=FillPattern.Solid)}),
      Diagram(graphics={Polygon(points={{0,50},{100,0},{0,-50},{0,50}}, lineColor={0,0,127},
        fillColor={0,0,127}, fillPattern=FillPattern.Solid)}),
      Documentation(info="<html><p>Connector with one input signal of type Real.</p></html>"));

  connector RealOutput = output Real "Real output signal"
    annotation (defaultComponentName="y",
      Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
        graphics={Polygon(points={{-100,100},{100,0},{-100,-100},{-100,100}}, lineColor={0,0,127},
        fillColor={255,255,255}, fillPattern=FillPattern.Solid)}),
      Diagram(graphics={Polygon(points={{-100,50},{0,0},{-100,-50},{-100,50}}, lineColor={0,0,127},
        fillColor={255,255,255}, fillPattern=FillPattern.Solid)}),
      Documentation(info="<html><p>Connector with one output signal of type Real.</p></html>"));

  connector BooleanInput = input Boolean "Boolean input signal"
    annotation (defaultComponentName="u",
      Icon(graphics={Polygon(points={{-100,100},{100,0},{-100,-100},{-100,100}}, lineColor={255,0,255},
        fillColor={255,0,255}, fillPattern=FillPattern.Solid)}),
      Documentation(info="<html><p>Connector with one input signal of type Boolean.</p></html>"));

  connector BooleanOutput = output Boolean "Boolean output signal"
    annotation (defaultComponentName="y",
      Icon(graphics={Polygon(points={{-100,100},{100,0},{-100,-100},{-100,100}}, lineColor={255,0,255},
        fillColor={255,255,255}, fillPattern=FillPattern.Solid)}),
      Documentation(info="<html><p>Connector with one output signal of type Boolean.</p></html>"));

  connector IntegerInput = input Integer "Integer input signal"
    annotation (defaultComponentName="u",
      Icon(graphics={Polygon(points={{-100,100},{100,0},{-100,-100},{-100,100}}, lineColor={255,127,0},
        fillColor={255,127,0}, fillPattern=FillPattern.Solid)}),
      Documentation(info="<html><p>Connector with one input signal of type Integer.</p></html>"));

  connector IntegerOutput = output Integer "Integer output signal"
    annotation (defaultComponentName="y",
      Icon(graphics={Polygon(points={{-100,100},{100,0},{-100,-100},{-100,100}}, lineColor={255,127,0},
        fillColor={255,255,255}, fillPattern=FillPattern.Solid)}),
      Documentation(info="<html><p>Connector with one output signal of type Integer.</p></html>"));

  partial block Block "Base of every block: the box icon and the name"
    annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
      graphics={Rectangle(extent={{-100,-100},{100,100}}, lineColor={0,0,127}, fillColor={255,255,255},
        fillPattern=FillPattern.Solid), Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p>Base block: a box with the instance name above it.</p></html>"));
  end Block;

  partial block SO "Single output"
    extends Block;
    RealOutput y "output signal" annotation (Placement(transformation(extent={{100,-10},{120,10}})));
    annotation (Documentation(info="<html><p>Block with one Real output.</p></html>"));
  end SO;

  partial block SISO "Single input, single output"
    extends Block;
    RealInput u "input signal" annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
    RealOutput y "output signal" annotation (Placement(transformation(extent={{100,-10},{120,10}})));
    annotation (Documentation(info="<html><p>Block with one Real input and one Real output.</p></html>"));
  end SISO;

  partial block SI2SO "Two inputs, single output"
    extends Block;
    RealInput u1 "first input" annotation (Placement(transformation(extent={{-140,40},{-100,80}})));
    RealInput u2 "second input" annotation (Placement(transformation(extent={{-140,-80},{-100,-40}})));
    RealOutput y "output signal" annotation (Placement(transformation(extent={{100,-10},{120,10}})));
    annotation (Documentation(info="<html><p>Block with two Real inputs and one Real output.</p></html>"));
  end SI2SO;

  partial block MISO "Several inputs, single output"
    extends Block;
    parameter Integer nin(min=1) = 2 "number of inputs";
    RealInput u[nin] "input signals" annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
    RealOutput y "output signal" annotation (Placement(transformation(extent={{100,-10},{120,10}})));
    annotation (Documentation(info="<html><p>Block with a vector of Real inputs and one Real output.</p></html>"));
  end MISO;

  partial block BooleanSO "Single Boolean output"
    extends Block;
    BooleanOutput y "output signal" annotation (Placement(transformation(extent={{100,-10},{120,10}})));
    annotation (Documentation(info="<html><p>Block with one Boolean output.</p></html>"));
  end BooleanSO;

  partial block BooleanSISO "Single Boolean input, single Boolean output"
    extends Block;
    BooleanInput u "input signal" annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
    BooleanOutput y "output signal" annotation (Placement(transformation(extent={{100,-10},{120,10}})));
    annotation (Documentation(info="<html><p>Block with one Boolean input and one Boolean output.</p></html>"));
  end BooleanSISO;

  partial block RealToBoolean "Single Real input, single Boolean output"
    extends Block;
    RealInput u "input signal" annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
    BooleanOutput y "output signal" annotation (Placement(transformation(extent={{100,-10},{120,10}})));
    annotation (Documentation(info="<html><p>Block with one Real input and one Boolean output.</p></html>"));
  end RealToBoolean;

  annotation (Documentation(info="<html><p>Real, Boolean and Integer signal connectors and the
partial blocks (SO, SISO, SI2SO, MISO, Boolean variants) that the blocks of <code>Control</code> and
<code>Controllers</code> extend.</p></html>"));
end Interfaces;
