<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="echo" guid="{5a1c2e0b-7d3f-4e61-9c2a-57a1e0000005}"
    description="y = prefix + u, length = strlen(y): String variables (echo.c)"
    generationTool="hand-written (delta-cosim tests)" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="echo" canHandleVariableCommunicationStepSize="true"
      canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true"/>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.25"/>
  <ModelVariables>
    <ScalarVariable name="prefix" valueReference="0" causality="parameter" variability="fixed" initial="exact"><String start="&gt; "/></ScalarVariable>
    <ScalarVariable name="u" valueReference="1" causality="input" variability="discrete"><String start=""/></ScalarVariable>
    <ScalarVariable name="y" valueReference="2" description="prefix + u" causality="output" variability="discrete" initial="calculated"><String/></ScalarVariable>
    <ScalarVariable name="length" valueReference="3" description="number of bytes of y" causality="output" variability="discrete" initial="calculated"><Integer/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3" dependencies="2" dependenciesKind="dependent"/>
      <Unknown index="4" dependencies="2" dependenciesKind="dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="3" dependencies="1 2"/>
      <Unknown index="4" dependencies="1 2"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
