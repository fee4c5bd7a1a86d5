<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Rossler" guid="{rossler-period-doubling}"
  description="Test FMU: Rossler's system (tests/python/test_systems/test_systems.c, -DROSSLER)"
  variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="rossler" canHandleVariableCommunicationStepSize="true"
    providesDirectionalDerivative="true"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="1" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="y" valueReference="2" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="z" valueReference="3" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="der(x)" valueReference="4" causality="local" variability="continuous" initial="calculated"><Real derivative="1"/></ScalarVariable>
    <ScalarVariable name="der(y)" valueReference="5" causality="local" variability="continuous" initial="calculated"><Real derivative="2"/></ScalarVariable>
    <ScalarVariable name="der(z)" valueReference="6" causality="local" variability="continuous" initial="calculated"><Real derivative="3"/></ScalarVariable>
    <ScalarVariable name="a" valueReference="7" causality="parameter" variability="fixed" initial="exact"><Real start="0.2" min="0.01" max="0.45"/></ScalarVariable>
    <ScalarVariable name="b" valueReference="8" causality="parameter" variability="fixed" initial="exact"><Real start="2"/></ScalarVariable>
    <ScalarVariable name="c" valueReference="9" causality="parameter" variability="fixed" initial="exact"><Real start="4"/></ScalarVariable>
    <ScalarVariable name="x0" valueReference="10" causality="parameter" variability="fixed" initial="exact"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="y0" valueReference="11" causality="parameter" variability="fixed" initial="exact"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="z0" valueReference="12" causality="parameter" variability="fixed" initial="exact"><Real start="0"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1"/>
      <Unknown index="2"/>
      <Unknown index="3"/>
    </Outputs>
    <Derivatives>
      <Unknown index="4" dependencies="2 3"/>
      <Unknown index="5" dependencies="1 2"/>
      <Unknown index="6" dependencies="1 3"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="1" dependencies="10"/>
      <Unknown index="2" dependencies="11"/>
      <Unknown index="3" dependencies="12"/>
      <Unknown index="4" dependencies="11 12"/>
      <Unknown index="5" dependencies="7 10 11"/>
      <Unknown index="6" dependencies="8 9 10 12"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
