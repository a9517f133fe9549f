<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="encoders" guid="{5ea52701-f9a2-b39c-0ab0-79808a469cd3}" description="Delta joint encoders at 2 kHz, optional quantisation to counts_per_rev (physics.md §7)." generationTool="delta-cosim fmu-kit" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="encoders" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusDiscard" description="Discarded calls"/>
    <Category name="logStatusError" description="Errors (always logged)"/>
    <Category name="logStatusFatal" description="Fatal errors (always logged)"/>
    <Category name="logAll" description="Everything else: calls that succeeded"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="1.0" stepSize="0.0005"/>
  <VendorAnnotations><Tool name="delta-cosim"><Rate period="1/2000" seconds="0.0005"/></Tool></VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="counts_per_rev" valueReference="0" description="Encoder counts per revolution; 0 = no quantisation (physics.md §7 option: 65536)" causality="parameter" variability="fixed" initial="exact"> <!-- index 1 -->
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="theta[1]" valueReference="1" description="Joint angle 1 of the plant" causality="input" variability="continuous"> <!-- index 2 -->
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta[2]" valueReference="2" description="Joint angle 2 of the plant" causality="input" variability="continuous"> <!-- index 3 -->
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta[3]" valueReference="3" description="Joint angle 3 of the plant" causality="input" variability="continuous"> <!-- index 4 -->
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="dtheta[1]" valueReference="4" description="Joint rate 1 of the plant" causality="input" variability="continuous"> <!-- index 5 -->
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="dtheta[2]" valueReference="5" description="Joint rate 2 of the plant" causality="input" variability="continuous"> <!-- index 6 -->
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="dtheta[3]" valueReference="6" description="Joint rate 3 of the plant" causality="input" variability="continuous"> <!-- index 7 -->
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="theta_m[1]" valueReference="7" description="Measured joint angle 1" causality="output" variability="discrete" initial="calculated"> <!-- index 8 -->
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta_m[2]" valueReference="8" description="Measured joint angle 2" causality="output" variability="discrete" initial="calculated"> <!-- index 9 -->
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta_m[3]" valueReference="9" description="Measured joint angle 3" causality="output" variability="discrete" initial="calculated"> <!-- index 10 -->
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="dtheta_m[1]" valueReference="10" description="Measured joint rate 1" causality="output" variability="discrete" initial="calculated"> <!-- index 11 -->
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="dtheta_m[2]" valueReference="11" description="Measured joint rate 2" causality="output" variability="discrete" initial="calculated"> <!-- index 12 -->
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="dtheta_m[3]" valueReference="12" description="Measured joint rate 3" causality="output" variability="discrete" initial="calculated"> <!-- index 13 -->
      <Real unit="rad/s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="8" dependencies="2"/>
      <Unknown index="9" dependencies="3"/>
      <Unknown index="10" dependencies="4"/>
      <Unknown index="11" dependencies="5"/>
      <Unknown index="12" dependencies="6"/>
      <Unknown index="13" dependencies="7"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="8" dependencies="1 2"/>
      <Unknown index="9" dependencies="1 3"/>
      <Unknown index="10" dependencies="1 4"/>
      <Unknown index="11" dependencies="1 5"/>
      <Unknown index="12" dependencies="1 6"/>
      <Unknown index="13" dependencies="1 7"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
