<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="encoders" instantiationToken="{53e2e0dc-639d-fbcf-c617-ad7021066f16}" description="Delta joint encoders at 2 kHz, optional quantisation to counts_per_rev (physics.md §7)." generationTool="delta-cosim fmu-kit" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="encoders" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true" hasEventMode="true" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false"/>
  <ScheduledExecution modelIdentifier="encoders" canGetAndSetFMUState="false" canSerializeFMUState="false"/>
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
  <ModelVariables>
    <Float64 name="time" valueReference="13" description="Simulation time" causality="independent" variability="continuous"/>
    <Int32 name="counts_per_rev" valueReference="0" description="Encoder counts per revolution; 0 = no quantisation (physics.md §7 option: 65536)" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Float64 name="theta" valueReference="1" description="Joint angle i of the plant" causality="input" variability="continuous" start="0.0 0.0 0.0" unit="rad"><Dimension start="3"/></Float64>
    <Float64 name="dtheta" valueReference="4" description="Joint rate i of the plant" causality="input" variability="continuous" start="0.0 0.0 0.0" unit="rad/s"><Dimension start="3"/></Float64>
    <Float64 name="theta_m" valueReference="7" description="Measured joint angle i" causality="output" variability="discrete" initial="calculated" clocks="14" unit="rad"><Dimension start="3"/></Float64>
    <Float64 name="dtheta_m" valueReference="10" description="Measured joint rate i" causality="output" variability="discrete" initial="calculated" clocks="14" unit="rad/s"><Dimension start="3"/></Float64>
    <Clock name="clock" valueReference="14" description="The sample clock: each activation is one tick of the model" causality="input" variability="discrete" intervalVariability="constant" intervalDecimal="0.0005" supportsFraction="true" resolution="2000" intervalCounter="1" priority="0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="7" dependencies="1"/>
    <Output valueReference="10" dependencies="4"/>
  </ModelStructure>
</fmiModelDescription>
