<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="NormalForm" guid="{normal-form-hopf-quintic}"
  description="Test FMU: the Hopf normal form with a quintic term (tests/python/test_systems/test_systems.c, -DNORMAL_FORM)"
  variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="normal_form" canHandleVariableCommunicationStepSize="true"
    providesDirectionalDerivative="true"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="1" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="y" valueReference="2" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="der(x)" valueReference="3" causality="local" variability="continuous" initial="calculated"><Real derivative="1"/></ScalarVariable>
    <ScalarVariable name="der(y)" valueReference="4" causality="local" variability="continuous" initial="calculated"><Real derivative="2"/></ScalarVariable>
    <ScalarVariable name="p" valueReference="5" causality="parameter" variability="fixed" initial="exact"><Real start="-0.1" min="-1" max="1"/></ScalarVariable>
    <ScalarVariable name="a" valueReference="6" causality="parameter" variability="fixed" initial="exact"><Real start="1"/></ScalarVariable>
    <ScalarVariable name="omega" valueReference="7" causality="parameter" variability="fixed" initial="exact"><Real start="6.283185307179586"/></ScalarVariable>
    <ScalarVariable name="x0" valueReference="8" causality="parameter" variability="fixed" initial="exact"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="y0" valueReference="9" causality="parameter" variability="fixed" initial="exact"><Real start="0"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1"/>
      <Unknown index="2"/>
    </Outputs>
    <Derivatives>
      <Unknown index="3" dependencies="1 2"/>
      <Unknown index="4" dependencies="1 2"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="1" dependencies="8"/>
      <Unknown index="2" dependencies="9"/>
      <Unknown index="3" dependencies="5 6 7 8 9"/>
      <Unknown index="4" dependencies="5 6 7 8 9"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
