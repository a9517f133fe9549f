<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="summing_lag" guid="{8b41378e-58be-6549-b9f6-ec05c9c002b2}" description="First-order lag of the sum of ten inputs, y&apos; = (u[1] + ... + u[10] - y)/T_c, exact discretisation with the inputs held over each step." generationTool="delta-cosim fmu-kit" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="summing_lag" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusDiscard" description="Discarded calls"/>
    <Category name="logStatusError" description="Errors (always logged)"/>
    <Category name="logStatusFatal" description="Fatal errors (always logged)"/>
    <Category name="logAll" description="Everything else: calls that succeeded"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="T_c" valueReference="0" description="Time constant (&gt; 0)" causality="parameter" variability="fixed" initial="exact"> <!-- index 1 -->
      <Real start="1.0" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="y0" valueReference="1" description="Initial output" causality="parameter" variability="fixed" initial="exact"> <!-- index 2 -->
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="2" description="Output (the state)" causality="output" variability="continuous" initial="calculated"> <!-- index 3 -->
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="u[1]" valueReference="3" description="Input, held over each step" causality="input" variability="continuous"> <!-- index 4 -->
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u[2]" valueReference="4" description="Input, held over each step" causality="input" variability="continuous"> <!-- index 5 -->
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u[3]" valueReference="5" description="Input, held over each step" causality="input" variability="continuous"> <!-- index 6 -->
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u[4]" valueReference="6" description="Input, held over each step" causality="input" variability="continuous"> <!-- index 7 -->
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u[5]" valueReference="7" description="Input, held over each step" causality="input" variability="continuous"> <!-- index 8 -->
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u[6]" valueReference="8" description="Input, held over each step" causality="input" variability="continuous"> <!-- index 9 -->
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u[7]" valueReference="9" description="Input, held over each step" causality="input" variability="continuous"> <!-- index 10 -->
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u[8]" valueReference="10" description="Input, held over each step" causality="input" variability="continuous"> <!-- index 11 -->
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u[9]" valueReference="11" description="Input, held over each step" causality="input" variability="continuous"> <!-- index 12 -->
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u[10]" valueReference="12" description="Input, held over each step" causality="input" variability="continuous"> <!-- index 13 -->
      <Real start="0.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="3" dependencies="1 2"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
