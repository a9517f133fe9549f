<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="attitude_sensor" instantiationToken="{5810c3b8-3164-afe0-29bd-dfe0b7391d81}" description="Sampled attitude and angular-velocity sensor with seeded noise (physics.md 4.7)." generationTool="delta-cosim fmu-kit" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="attitude_sensor" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true" hasEventMode="true" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false"/>
  <ScheduledExecution modelIdentifier="attitude_sensor" canGetAndSetFMUState="false" canSerializeFMUState="false"/>
  <UnitDefinitions>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="1"/>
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
    <Float64 name="time" valueReference="42" description="Simulation time" causality="independent" variability="continuous"/>
    <Float64 name="period" valueReference="0" description="Sampling period (&gt; 0); it samples on this clock whatever the communication step" causality="parameter" variability="fixed" initial="exact" start="0.001" unit="s"/>
    <Boolean name="noise" valueReference="1" description="Add seeded Gaussian noise" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="sigma_R" valueReference="2" description="Attitude noise: R_m = R exp(n^), n ~ N(0, sigma_R^2 1)" causality="parameter" variability="fixed" initial="exact" start="0.001" unit="rad"/>
    <Float64 name="sigma_omega" valueReference="3" description="Angular-velocity noise standard deviation" causality="parameter" variability="fixed" initial="exact" start="0.001" unit="rad/s"/>
    <Int32 name="seed" valueReference="4" description="Noise seed (same seed, same noise)" causality="parameter" variability="fixed" initial="exact" start="1"/>
    <Float64 name="R" valueReference="10" description="True attitude R" causality="input" variability="continuous" start="1.0 0.0 0.0 0.0 1.0 0.0 0.0 0.0 1.0" unit="1"><Dimension start="3"/><Dimension start="3"/></Float64>
    <Float64 name="omega" valueReference="19" description="True body angular velocity" causality="input" variability="continuous" start="0.0 0.0 0.0" unit="rad/s"><Dimension start="3"/></Float64>
    <Float64 name="R_m" valueReference="30" description="Measured attitude R_m = R exp(n^)" causality="output" variability="discrete" initial="calculated" clocks="43" unit="1"><Dimension start="3"/><Dimension start="3"/></Float64>
    <Float64 name="omega_m" valueReference="39" description="Measured angular velocity" causality="output" variability="discrete" initial="calculated" clocks="43" unit="rad/s"><Dimension start="3"/></Float64>
    <Clock name="clock" valueReference="43" description="The sample clock: each activation is one tick of the model" causality="input" variability="discrete" intervalVariability="fixed" supportsFraction="true" priority="0"><Annotations><Annotation type="org.delta-cosim"><Interval parameter="period"/></Annotation></Annotations></Clock>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="30" dependencies="10"/>
    <Output valueReference="39" dependencies="19"/>
  </ModelStructure>
</fmiModelDescription>
