<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="joint_controller" instantiationToken="{188d2e8e-5a18-b9fc-1259-7af00a922403}" description="Delta joint controller at 2 kHz: computed-torque feed-forward + PD with saturation (physics.md §7)." generationTool="delta-cosim fmu-kit" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="joint_controller" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true" hasEventMode="true" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false"/>
  <ScheduledExecution modelIdentifier="joint_controller" canGetAndSetFMUState="false" canSerializeFMUState="false"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="1"/>
    <Unit name="N.m/rad"><BaseUnit kg="1" m="2" s="-2" rad="-1"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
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
    <Float64 name="time" valueReference="42" description="Simulation time" causality="independent" variability="continuous"/>
    <Float64 name="H" valueReference="0" description="Base radius, O to motor axis (physics.md §2.1)" causality="parameter" variability="fixed" initial="exact" start="0.2" unit="m"/>
    <Float64 name="h" valueReference="1" description="Platform radius, P to forearm joint C_i" causality="parameter" variability="fixed" initial="exact" start="0.05" unit="m"/>
    <Float64 name="a" valueReference="2" description="Arm (input link) length" causality="parameter" variability="fixed" initial="exact" start="0.3" unit="m"/>
    <Float64 name="b" valueReference="3" description="Forearm (parallelogram) length" causality="parameter" variability="fixed" initial="exact" start="0.8" unit="m"/>
    <Float64 name="m_p" valueReference="4" description="Platform + camera + paddle mass" causality="parameter" variability="fixed" initial="exact" start="1.0" unit="kg"/>
    <Float64 name="m_a" valueReference="5" description="Half of the arm mass (at A_i and B_i)" causality="parameter" variability="fixed" initial="exact" start="0.4" unit="kg"/>
    <Float64 name="m_b" valueReference="6" description="Half of the forearm-pair mass (at B_i and C_i)" causality="parameter" variability="fixed" initial="exact" start="0.15" unit="kg"/>
    <Float64 name="I_m" valueReference="7" description="Motor + gearbox + shaft inertia at the joint" causality="parameter" variability="fixed" initial="exact" start="0.01" unit="kg.m2"/>
    <Float64 name="b_v" valueReference="8" description="Joint viscous friction" causality="parameter" variability="fixed" initial="exact" start="0.0" unit="N.m.s/rad"/>
    <Float64 name="g" valueReference="9" description="Gravity, along -e_z" causality="parameter" variability="fixed" initial="exact" start="9.81" unit="m/s2"/>
    <Float64 name="r_b" valueReference="10" description="Forearm mass fraction at the platform end (physics.md §3.1)" causality="parameter" variability="fixed" initial="exact" start="0.5" unit="1"/>
    <Float64 name="K_p" valueReference="11" description="Proportional gain (physics.md §7)" causality="parameter" variability="fixed" initial="exact" start="600.0" unit="N.m/rad"/>
    <Float64 name="K_d" valueReference="12" description="Derivative gain" causality="parameter" variability="fixed" initial="exact" start="20.0" unit="N.m.s/rad"/>
    <Float64 name="tau_max" valueReference="13" description="Joint torque limit (saturation)" causality="parameter" variability="fixed" initial="exact" start="40.0" unit="N.m"/>
    <Boolean name="feedforward" valueReference="14" description="Computed-torque feed-forward on" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="t0" valueReference="15" description="Segment start time" causality="input" variability="continuous" start="0.0" unit="s"/>
    <Float64 name="duration" valueReference="16" description="Segment duration T (&gt; 0)" causality="input" variability="continuous" start="0.008333333333333333" unit="s"/>
    <Float64 name="p_i" valueReference="17" description="Segment initial position x/y/z" causality="input" variability="continuous" start="0.0 0.0 -0.75" unit="m"><Dimension start="3"/></Float64>
    <Float64 name="v_i" valueReference="20" description="Segment initial velocity x/y/z" causality="input" variability="continuous" start="0.0 0.0 0.0" unit="m/s"><Dimension start="3"/></Float64>
    <Float64 name="a_m" valueReference="23" description="Segment peak acceleration x/y/z" causality="input" variability="continuous" start="0.0 0.0 0.0" unit="m/s2"><Dimension start="3"/></Float64>
    <Float64 name="theta_m" valueReference="26" description="Measured joint angle 1 (start: IK of home); Measured joint angle 2; Measured joint angle 3" causality="input" variability="continuous" start="0.27373707754004495 0.27373707754004495 0.27373707754004495" unit="rad"><Dimension start="3"/></Float64>
    <Float64 name="dtheta_m" valueReference="29" description="Measured joint rate i" causality="input" variability="continuous" start="0.0 0.0 0.0" unit="rad/s"><Dimension start="3"/></Float64>
    <Float64 name="tau" valueReference="32" description="Joint torque command 1, held over the step; Joint torque command 2; Joint torque command 3" causality="output" variability="discrete" initial="calculated" clocks="43" unit="N.m"><Dimension start="3"/></Float64>
    <Float64 name="P_d" valueReference="35" description="Desired platform position x (segment at t); Desired platform position y; Desired platform position z" causality="output" variability="discrete" initial="calculated" clocks="43" unit="m"><Dimension start="3"/></Float64>
    <Float64 name="theta_d" valueReference="38" description="Desired joint angle 1 = IK(P_d); Desired joint angle 2; Desired joint angle 3" causality="output" variability="discrete" initial="calculated" clocks="43" unit="rad"><Dimension start="3"/></Float64>
    <Boolean name="saturated" valueReference="41" description="Some |tau_i| reached tau_max" causality="output" variability="discrete" initial="calculated" clocks="43"/>
    <Clock name="clock" valueReference="43" description="The sample clock: each activation is one tick of the model" causality="input" variability="discrete" intervalVariability="constant" intervalDecimal="0.0005" supportsFraction="true" resolution="2000" intervalCounter="1" priority="0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="32" dependencies="15 16 17 20 23 26 29"/>
    <Output valueReference="35" dependencies="15 16 17 20 23"/>
    <Output valueReference="38" dependencies="15 16 17 20 23"/>
    <Output valueReference="41" dependencies="15 16 17 20 23 26 29"/>
  </ModelStructure>
</fmiModelDescription>
