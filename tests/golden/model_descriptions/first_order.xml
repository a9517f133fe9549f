<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="first_order" guid="{192060f7-ee48-fabc-58a1-20a5f676fedd}" description="First-order lag y&apos; = (u - y)/T_c, exact discretisation with u held over each step." generationTool="delta-cosim fmu-kit" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="first_order" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true"/>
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
    <ScalarVariable name="u" valueReference="2" description="Input, held over each step" causality="input" variability="continuous"> <!-- index 3 -->
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="3" description="Output (the state)" causality="output" variability="continuous" initial="calculated"> <!-- index 4 -->
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="debug_panic_at_step" valueReference="4" description="Test hook: panic inside step number k (0 = never)" causality="parameter" variability="fixed" initial="exact"> <!-- index 5 -->
      <Integer start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="4" dependencies="1 2 5"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
