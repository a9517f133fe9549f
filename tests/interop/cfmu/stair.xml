<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="stair" guid="{5a1c2e0b-7d3f-4e61-9c2a-57a1e0000014}"
    description="counter += 1 every second; at counter = 10 fmi2DoStep returns fmi2Discard with fmi2Terminated = terminate (stair.c, after the Reference FMU Stair)"
    generationTool="hand-written (delta-cosim tests)" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="stair" canHandleVariableCommunicationStepSize="true"
      canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true"/>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.2"/>
  <ModelVariables>
    <ScalarVariable name="counter" valueReference="0" description="counts the seconds" causality="output" variability="discrete" initial="exact"><Integer start="1"/></ScalarVariable>
    <ScalarVariable name="terminate" valueReference="1" description="ask to terminate when counter reaches 10 (else a plain fmi2Discard)" causality="parameter" variability="fixed" initial="exact"><Boolean start="true"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies=""/>
    </Outputs>
  </ModelStructure>
</fmiModelDescription>
