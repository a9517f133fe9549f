<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="camera" instantiationToken="{d82c281d-2fce-9b59-99c3-6531a5d2c336}" description="Eye-in-hand pinhole camera at 120 Hz with r-frame latency and seeded pixel noise (physics.md §6.2)." generationTool="delta-cosim fmu-kit" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="camera" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true" hasEventMode="true" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false"/>
  <ScheduledExecution modelIdentifier="camera" canGetAndSetFMUState="false" canSerializeFMUState="false"/>
  <UnitDefinitions>
    <Unit name="px"/>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="1"/>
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
    <Float64 name="time" valueReference="36" description="Simulation time" causality="independent" variability="continuous"/>
    <Float64 name="f" valueReference="0" description="Focal length (&gt; 0)" causality="parameter" variability="fixed" initial="exact" start="800.0" unit="px"/>
    <Float64 name="c_x" valueReference="1" description="Principal point, column" causality="parameter" variability="fixed" initial="exact" start="320.0" unit="px"/>
    <Float64 name="c_y" valueReference="2" description="Principal point, row" causality="parameter" variability="fixed" initial="exact" start="240.0" unit="px"/>
    <Float64 name="width" valueReference="3" description="Image width (&gt; 0)" causality="parameter" variability="fixed" initial="exact" start="640.0" unit="px"/>
    <Float64 name="height" valueReference="4" description="Image height (&gt; 0)" causality="parameter" variability="fixed" initial="exact" start="480.0" unit="px"/>
    <Float64 name="ball_radius" valueReference="5" description="Ball radius rho_b (&gt; 0)" causality="parameter" variability="fixed" initial="exact" start="0.02" unit="m"/>
    <Float64 name="offset" valueReference="6" description="Lens centre from P, ^E p_C x/y/z" causality="parameter" variability="fixed" initial="exact" start="0.0 0.0 -0.05" unit="m"><Dimension start="3"/></Float64>
    <Int32 name="latency" valueReference="9" description="Latency r in frames (&gt;= 1): frame k is released at t_{k+r}" causality="parameter" variability="fixed" initial="exact" start="2"/>
    <Boolean name="noise" valueReference="10" description="Gaussian pixel noise on" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="sigma_uv" valueReference="11" description="Noise standard deviation of u and v (&gt;= 0)" causality="parameter" variability="fixed" initial="exact" start="0.1" unit="px"/>
    <Float64 name="sigma_d" valueReference="12" description="Noise standard deviation of d (&gt;= 0)" causality="parameter" variability="fixed" initial="exact" start="0.2" unit="px"/>
    <Int32 name="seed" valueReference="13" description="Noise generator seed (same seed, same noise)" causality="parameter" variability="fixed" initial="exact" start="1"/>
    <Float64 name="period" valueReference="26" description="Frame period T (&gt; 0); it samples on this clock whatever the communication step" causality="parameter" variability="fixed" initial="exact" start="0.008333333333333333" unit="s"/>
    <Float64 name="P" valueReference="14" description="Platform position x/y/z" causality="input" variability="continuous" start="0.0 0.0 -0.75" unit="m"><Dimension start="3"/></Float64>
    <Float64 name="p_ball" valueReference="17" description="Ball position x/y/z" causality="input" variability="continuous" start="0.0 0.0 -1.15" unit="m"><Dimension start="3"/></Float64>
    <Float64 name="u" valueReference="20" description="Column of the ball centre in the released frame" causality="output" variability="discrete" initial="calculated" clocks="37" unit="px"/>
    <Float64 name="v" valueReference="21" description="Row of the ball centre" causality="output" variability="discrete" initial="calculated" clocks="37" unit="px"/>
    <Float64 name="d" valueReference="22" description="Apparent ball diameter" causality="output" variability="discrete" initial="calculated" clocks="37" unit="px"/>
    <Boolean name="valid" valueReference="23" description="Ball in front of the lens and inside the image" causality="output" variability="discrete" initial="calculated" clocks="37"/>
    <Float64 name="t_capture" valueReference="24" description="Capture time of the released frame" causality="output" variability="discrete" initial="calculated" clocks="37" unit="s"/>
    <Int32 name="frame" valueReference="25" description="Index of the released frame (-1 before the first)" causality="output" variability="discrete" initial="calculated" clocks="37"/>
    <Float64 name="R_WC" valueReference="27" description="Mounting ^W R_C (a rotation): diag(1, -1, -1) looks down (physics.md §6.2), [[0,0,1],[-1,0,0],[0,-1,0]] along +x_W (§9.1)" causality="parameter" variability="fixed" initial="exact" start="1.0 0.0 0.0 0.0 -1.0 0.0 0.0 0.0 -1.0" unit="1"><Dimension start="3"/><Dimension start="3"/></Float64>
    <Clock name="clock" valueReference="37" description="The sample clock: each activation is one tick of the model" causality="input" variability="discrete" intervalVariability="fixed" supportsFraction="true" priority="0"><Annotations><Annotation type="org.delta-cosim"><Interval parameter="period"/></Annotation></Annotations></Clock>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="20" dependencies=""/>
    <Output valueReference="21" dependencies=""/>
    <Output valueReference="22" dependencies=""/>
    <Output valueReference="23" dependencies=""/>
    <Output valueReference="24" dependencies=""/>
    <Output valueReference="25" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
