<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="robot_controller" instantiationToken="{b2695207-2930-d059-1437-7493fdfe1e9c}" description="Robotenis controller as FMI 3.0 Scheduled Execution: camera, visual controller and planner at 1/120 s, encoders and joint controller at 1/2000 s (two model partitions)." generationTool="delta-cosim fmu-kit" variableNamingConvention="structured">
  <ScheduledExecution modelIdentifier="robot_controller" canGetAndSetFMUState="false" canSerializeFMUState="false"/>
  <UnitDefinitions>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="px"/>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusDiscard" description="Discarded calls"/>
    <Category name="logStatusError" description="Errors (always logged)"/>
    <Category name="logStatusFatal" description="Fatal errors (always logged)"/>
    <Category name="logAll" description="Everything else: calls that succeeded"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="1.0"/>
  <ModelVariables>
    <Float64 name="time" valueReference="67" description="Simulation time" causality="independent" variability="continuous"/>
    <Float64 name="theta" valueReference="0" description="Joint angle i of the plant" causality="input" variability="continuous" start="0.27373707754004495 0.27373707754004495 0.27373707754004495" unit="rad"><Dimension start="3"/></Float64>
    <Float64 name="dtheta" valueReference="3" description="Joint rate i of the plant" causality="input" variability="continuous" start="0.0 0.0 0.0" unit="rad/s"><Dimension start="3"/></Float64>
    <Float64 name="P" valueReference="6" description="Platform position x/y/z" causality="input" variability="continuous" start="0.0 0.0 -0.75" unit="m"><Dimension start="3"/></Float64>
    <Float64 name="p_ball" valueReference="9" description="Ball position x/y/z" causality="input" variability="continuous" start="0.0 0.0 -1.15" unit="m"><Dimension start="3"/></Float64>
    <Float64 name="visual_controller.p_star" valueReference="12" description="Visual controller target ^C p* x/y/z (camera frame)" causality="parameter" variability="fixed" initial="exact" start="0.0 0.0 0.35" unit="m"><Dimension start="3"/></Float64>
    <Float64 name="encoders.theta_m" valueReference="15" description="Measured joint angle i" causality="output" variability="discrete" initial="calculated" clocks="69" unit="rad"><Dimension start="3"/></Float64>
    <Float64 name="encoders.dtheta_m" valueReference="18" description="Measured joint rate i" causality="output" variability="discrete" initial="calculated" clocks="69" unit="rad/s"><Dimension start="3"/></Float64>
    <Float64 name="joint_controller.tau" valueReference="21" description="Joint torque command i" causality="output" variability="discrete" initial="calculated" clocks="69" unit="N.m"><Dimension start="3"/></Float64>
    <Float64 name="joint_controller.P_d" valueReference="24" description="Desired platform position x/y/z" causality="output" variability="discrete" initial="calculated" clocks="69" unit="m"><Dimension start="3"/></Float64>
    <Float64 name="joint_controller.theta_d" valueReference="27" description="Desired joint angle i" causality="output" variability="discrete" initial="calculated" clocks="69" unit="rad"><Dimension start="3"/></Float64>
    <Boolean name="joint_controller.saturated" valueReference="30" description="Some |tau_i| reached tau_max" causality="output" variability="discrete" initial="calculated" clocks="69"/>
    <Float64 name="camera.u" valueReference="31" description="Column of the ball centre in the released frame" causality="output" variability="discrete" initial="calculated" clocks="68" unit="px"/>
    <Float64 name="camera.v" valueReference="32" description="Row of the ball centre" causality="output" variability="discrete" initial="calculated" clocks="68" unit="px"/>
    <Float64 name="camera.d" valueReference="33" description="Apparent ball diameter" causality="output" variability="discrete" initial="calculated" clocks="68" unit="px"/>
    <Boolean name="camera.valid" valueReference="34" description="Ball in front of the lens and inside the image" causality="output" variability="discrete" initial="calculated" clocks="68"/>
    <Float64 name="camera.t_capture" valueReference="35" description="Capture time of the released frame" causality="output" variability="discrete" initial="calculated" clocks="68" unit="s"/>
    <Int32 name="camera.frame" valueReference="36" description="Index of the released frame (-1 before the first)" causality="output" variability="discrete" initial="calculated" clocks="68"/>
    <Float64 name="visual_controller.p_f" valueReference="37" description="Planner target x/y/z" causality="output" variability="discrete" initial="calculated" clocks="68" unit="m"><Dimension start="3"/></Float64>
    <Float64 name="visual_controller.u_cmd" valueReference="40" description="Camera velocity command x/y/z" causality="output" variability="discrete" initial="calculated" clocks="68" unit="m/s"><Dimension start="3"/></Float64>
    <Float64 name="visual_controller.e_hat" valueReference="43" description="Delay-compensated error x/y/z" causality="output" variability="discrete" initial="calculated" clocks="68" unit="m"><Dimension start="3"/></Float64>
    <Int32 name="visual_controller.n" valueReference="46" description="n of lambda = 1/(nT)" causality="output" variability="discrete" initial="calculated" clocks="68"/>
    <Int32 name="visual_controller.status" valueReference="47" description="Visual controller status code" causality="output" variability="discrete" initial="calculated" clocks="68"/>
    <Boolean name="visual_controller.hold" valueReference="48" description="u = 0 this tick" causality="output" variability="discrete" initial="calculated" clocks="68"/>
    <Float64 name="planner.t0" valueReference="49" description="Start time of the segment" causality="output" variability="discrete" initial="calculated" clocks="68" unit="s"/>
    <Float64 name="planner.duration" valueReference="50" description="Segment duration T" causality="output" variability="discrete" initial="calculated" clocks="68" unit="s"/>
    <Float64 name="planner.p_i" valueReference="51" description="Segment initial position x/y/z" causality="output" variability="discrete" initial="calculated" clocks="68" unit="m"><Dimension start="3"/></Float64>
    <Float64 name="planner.v_i" valueReference="54" description="Segment initial velocity x/y/z" causality="output" variability="discrete" initial="calculated" clocks="68" unit="m/s"><Dimension start="3"/></Float64>
    <Float64 name="planner.a_m" valueReference="57" description="Segment peak acceleration x/y/z" causality="output" variability="discrete" initial="calculated" clocks="68" unit="m/s2"><Dimension start="3"/></Float64>
    <Boolean name="planner.saturated" valueReference="60" description="Some axis was clamped" causality="output" variability="discrete" initial="calculated" clocks="68"/>
    <Float64 name="planner.p_ref" valueReference="61" description="Reference position x/y/z now" causality="output" variability="discrete" initial="calculated" clocks="68" unit="m"><Dimension start="3"/></Float64>
    <Float64 name="planner.v_ref" valueReference="64" description="Reference velocity x/y/z now" causality="output" variability="discrete" initial="calculated" clocks="68" unit="m/s"><Dimension start="3"/></Float64>
    <Clock name="visual_clock" valueReference="68" description="Camera, visual controller and planner: one activation per frame" causality="input" variability="discrete" intervalVariability="constant" intervalDecimal="0.008333333333333333" supportsFraction="true" resolution="120" intervalCounter="1" priority="0"/>
    <Clock name="joint_clock" valueReference="69" description="Encoders and joint controller: one activation per joint-loop tick" causality="input" variability="discrete" intervalVariability="constant" intervalDecimal="0.0005" supportsFraction="true" resolution="2000" intervalCounter="1" priority="1"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="15"/>
    <Output valueReference="18"/>
    <Output valueReference="21"/>
    <Output valueReference="24"/>
    <Output valueReference="27"/>
    <Output valueReference="30"/>
    <Output valueReference="31"/>
    <Output valueReference="32"/>
    <Output valueReference="33"/>
    <Output valueReference="34"/>
    <Output valueReference="35"/>
    <Output valueReference="36"/>
    <Output valueReference="37"/>
    <Output valueReference="40"/>
    <Output valueReference="43"/>
    <Output valueReference="46"/>
    <Output valueReference="47"/>
    <Output valueReference="48"/>
    <Output valueReference="49"/>
    <Output valueReference="50"/>
    <Output valueReference="51"/>
    <Output valueReference="54"/>
    <Output valueReference="57"/>
    <Output valueReference="60"/>
    <Output valueReference="61"/>
    <Output valueReference="64"/>
  </ModelStructure>
</fmiModelDescription>
