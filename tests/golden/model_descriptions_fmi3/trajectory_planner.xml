<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="trajectory_planner" instantiationToken="{b234dc3e-d86c-a202-9d6a-619a0b28c043}" description="Sinusoidal-jerk trajectory planner with MVS/MAS/MJS saturation (physics.md §5)." generationTool="delta-cosim fmu-kit" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="trajectory_planner" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true" hasEventMode="true" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false"/>
  <ScheduledExecution modelIdentifier="trajectory_planner" canGetAndSetFMUState="false" canSerializeFMUState="false"/>
  <UnitDefinitions>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="m/s3"><BaseUnit m="1" s="-3"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusDiscard" description="Discarded calls"/>
    <Category name="logStatusError" description="Errors (always logged)"/>
    <Category name="logStatusFatal" description="Fatal errors (always logged)"/>
    <Category name="logAll" description="Everything else: calls that succeeded"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="1.0" stepSize="0.008333333333333333"/>
  <ModelVariables>
    <Float64 name="time" valueReference="29" description="Simulation time" causality="independent" variability="continuous"/>
    <Float64 name="v_max" valueReference="0" description="Velocity limit per axis MVS (&gt; 0)" causality="parameter" variability="fixed" initial="exact" start="4.0" unit="m/s"/>
    <Float64 name="a_lim" valueReference="1" description="Acceleration limit per axis MAS (&gt; 0)" causality="parameter" variability="fixed" initial="exact" start="20.0" unit="m/s2"/>
    <Float64 name="j_lim" valueReference="2" description="Jerk limit per axis MJS (&gt; 0)" causality="parameter" variability="fixed" initial="exact" start="8000.0" unit="m/s3"/>
    <Boolean name="isotropic" valueReference="3" description="Scale the three a_m by one factor (keeps the direction) instead of Fig. 8 per axis" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="period" valueReference="28" description="Planner period T (&gt; 0), the segment duration; it samples on this clock whatever the communication step" causality="parameter" variability="fixed" initial="exact" start="0.008333333333333333" unit="s"/>
    <Float64 name="p_f" valueReference="4" description="Target x from the visual controller; Target y; Target z" causality="input" variability="continuous" start="0.0 0.0 -0.75" unit="m"><Dimension start="3"/></Float64>
    <Float64 name="P_meas" valueReference="7" description="Measured platform x (initial reference only); Measured platform y; Measured platform z" causality="input" variability="continuous" start="0.0 0.0 -0.75" unit="m"><Dimension start="3"/></Float64>
    <Float64 name="t0" valueReference="10" description="Start time of the segment started now" causality="output" variability="discrete" initial="calculated" clocks="30" unit="s"/>
    <Float64 name="duration" valueReference="11" description="Segment duration T" causality="output" variability="discrete" initial="calculated" clocks="30" unit="s"/>
    <Float64 name="p_i" valueReference="12" description="Segment initial position x/y/z" causality="output" variability="discrete" initial="calculated" clocks="30" unit="m"><Dimension start="3"/></Float64>
    <Float64 name="v_i" valueReference="15" description="Segment initial velocity x/y/z" causality="output" variability="discrete" initial="calculated" clocks="30" unit="m/s"><Dimension start="3"/></Float64>
    <Float64 name="a_m" valueReference="18" description="Segment peak acceleration x/y/z" causality="output" variability="discrete" initial="calculated" clocks="30" unit="m/s2"><Dimension start="3"/></Float64>
    <Boolean name="saturated" valueReference="21" description="Some axis was clamped: p_f is not reached this period" causality="output" variability="discrete" initial="calculated" clocks="30"/>
    <Float64 name="p_ref" valueReference="22" description="Reference position x now (previous segment); Reference position y now; Reference position z now" causality="output" variability="discrete" initial="calculated" clocks="30" unit="m"><Dimension start="3"/></Float64>
    <Float64 name="v_ref" valueReference="25" description="Reference velocity x now (previous segment); Reference velocity y now; Reference velocity z now" causality="output" variability="discrete" initial="calculated" clocks="30" unit="m/s"><Dimension start="3"/></Float64>
    <Clock name="clock" valueReference="30" description="The sample clock: each activation is one tick of the model" causality="input" variability="discrete" intervalVariability="fixed" supportsFraction="true" priority="0"><Annotations><Annotation type="org.delta-cosim"><Interval parameter="period"/></Annotation></Annotations></Clock>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="10" dependencies="4 7"/>
    <Output valueReference="11" dependencies="4 7"/>
    <Output valueReference="12" dependencies="4 7"/>
    <Output valueReference="15" dependencies="4 7"/>
    <Output valueReference="18" dependencies="4 7"/>
    <Output valueReference="21" dependencies="4 7"/>
    <Output valueReference="22" dependencies="7"/>
    <Output valueReference="25" dependencies="7"/>
  </ModelStructure>
</fmiModelDescription>
