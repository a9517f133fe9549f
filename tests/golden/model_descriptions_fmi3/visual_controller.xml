<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="visual_controller" instantiationToken="{29cd7b2f-917e-d7be-7b6b-8eaaa878927b}" description="Static/dynamic position-based visual controller with delay compensation (physics.md §6.3-§6.5)." generationTool="delta-cosim fmu-kit" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="visual_controller" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true" hasEventMode="true" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false"/>
  <ScheduledExecution modelIdentifier="visual_controller" canGetAndSetFMUState="false" canSerializeFMUState="false"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="1"/>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="px"/>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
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
    <Float64 name="time" valueReference="70" description="Simulation time" causality="independent" variability="continuous"/>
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
    <Float64 name="eps_s" valueReference="11" description="Inverse-singularity threshold on |s_i|/(a b) (physics.md §2.6)" causality="parameter" variability="fixed" initial="exact" start="0.05" unit="1"/>
    <Float64 name="eps_N" valueReference="12" description="Direct-singularity threshold on |det N|/b^3" causality="parameter" variability="fixed" initial="exact" start="0.05" unit="1"/>
    <Float64 name="kappa_max" valueReference="13" description="Condition-number limit" causality="parameter" variability="fixed" initial="exact" start="10.0" unit="1"/>
    <Float64 name="p_star" valueReference="14" description="Target ^C p* of the ball, camera frame x (initial, law 1); Target ^C p*, camera frame y; Target ^C p*, camera frame z (depth)" causality="parameter" variability="fixed" initial="exact" start="0.0 0.0 0.35" unit="m"><Dimension start="3"/></Float64>
    <Int32 name="law" valueReference="17" description="0 static (§6.3), 1 dynamic (§6.4)" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Float64 name="v_star" valueReference="18" description="Relative target velocity ^C v* x (law 1); Relative target velocity ^C v* y; Relative target velocity ^C v* z" causality="parameter" variability="fixed" initial="exact" start="0.0 0.0 0.0" unit="m/s"><Dimension start="3"/></Float64>
    <Int32 name="n_min" valueReference="21" description="Smallest n of lambda = 1/(nT) (&gt;= 1)" causality="parameter" variability="fixed" initial="exact" start="1"/>
    <Int32 name="n_max" valueReference="22" description="Largest n (&gt;= n_min)" causality="parameter" variability="fixed" initial="exact" start="30"/>
    <Float64 name="v_max" valueReference="23" description="Velocity limit per axis for the n choice (&gt; 0)" causality="parameter" variability="fixed" initial="exact" start="4.0" unit="m/s"/>
    <Float64 name="qdot_max" valueReference="24" description="Joint speed limit for the n choice (&gt; 0)" causality="parameter" variability="fixed" initial="exact" start="25.0" unit="rad/s"/>
    <Int32 name="latency" valueReference="25" description="Camera latency r in frames (1..=15)" causality="parameter" variability="fixed" initial="exact" start="2"/>
    <Int32 name="estimator" valueReference="26" description="Ball velocity: 0 first difference, 1 alpha-beta filter" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Float64 name="alpha" valueReference="27" description="Alpha-beta position gain, (0, 1]" causality="parameter" variability="fixed" initial="exact" start="0.5" unit="1"/>
    <Float64 name="beta" valueReference="28" description="Alpha-beta velocity gain, (0, 2)" causality="parameter" variability="fixed" initial="exact" start="0.1" unit="1"/>
    <Int32 name="interface" valueReference="29" description="p_f: 0 p_ref + (T/2)(v_ref + u) (§6.5), 1 p_ref + T u" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Float64 name="f" valueReference="30" description="Focal length (&gt; 0)" causality="parameter" variability="fixed" initial="exact" start="800.0" unit="px"/>
    <Float64 name="c_x" valueReference="31" description="Principal point, column" causality="parameter" variability="fixed" initial="exact" start="320.0" unit="px"/>
    <Float64 name="c_y" valueReference="32" description="Principal point, row" causality="parameter" variability="fixed" initial="exact" start="240.0" unit="px"/>
    <Float64 name="width" valueReference="33" description="Image width (&gt; 0)" causality="parameter" variability="fixed" initial="exact" start="640.0" unit="px"/>
    <Float64 name="height" valueReference="34" description="Image height (&gt; 0)" causality="parameter" variability="fixed" initial="exact" start="480.0" unit="px"/>
    <Float64 name="ball_radius" valueReference="35" description="Ball radius rho_b (&gt; 0)" causality="parameter" variability="fixed" initial="exact" start="0.02" unit="m"/>
    <Float64 name="offset" valueReference="36" description="Lens centre from P, ^E p_C x/y/z" causality="parameter" variability="fixed" initial="exact" start="0.0 0.0 -0.05" unit="m"><Dimension start="3"/></Float64>
    <Boolean name="workspace" valueReference="39" description="Hold when p_f leaves the workspace cylinder (else reachability only)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="workspace_radius" valueReference="40" description="Workspace cylinder radius (physics.md §2.1)" causality="parameter" variability="fixed" initial="exact" start="0.3" unit="m"/>
    <Float64 name="workspace_z_min" valueReference="41" description="Workspace lowest z" causality="parameter" variability="fixed" initial="exact" start="-0.95" unit="m"/>
    <Float64 name="workspace_z_max" valueReference="42" description="Workspace highest z" causality="parameter" variability="fixed" initial="exact" start="-0.55" unit="m"/>
    <Float64 name="period" valueReference="69" description="Visual period T (&gt; 0); it samples on this clock whatever the communication step" causality="parameter" variability="fixed" initial="exact" start="0.008333333333333333" unit="s"/>
    <Float64 name="u" valueReference="43" description="Released frame: column of the ball centre" causality="input" variability="continuous" start="0.0" unit="px"/>
    <Float64 name="v" valueReference="44" description="Released frame: row of the ball centre" causality="input" variability="continuous" start="0.0" unit="px"/>
    <Float64 name="d" valueReference="45" description="Released frame: apparent diameter" causality="input" variability="continuous" start="0.0" unit="px"/>
    <Boolean name="valid" valueReference="46" description="Released frame is valid" causality="input" variability="discrete" start="false"/>
    <Float64 name="t_capture" valueReference="47" description="Capture time of the released frame" causality="input" variability="continuous" start="0.0" unit="s"/>
    <Float64 name="theta" valueReference="48" description="Joint angle 1 at t_k (start: IK of home); Joint angle 2 at t_k; Joint angle 3 at t_k" causality="input" variability="continuous" start="0.27373707754004495 0.27373707754004495 0.27373707754004495" unit="rad"><Dimension start="3"/></Float64>
    <Float64 name="p_ref" valueReference="51" description="Planner reference position x/y/z at t_k" causality="input" variability="continuous" start="0.0 0.0 -0.75" unit="m"><Dimension start="3"/></Float64>
    <Float64 name="v_ref" valueReference="54" description="Planner reference velocity x/y/z at t_k" causality="input" variability="continuous" start="0.0 0.0 0.0" unit="m/s"><Dimension start="3"/></Float64>
    <Float64 name="p_f" valueReference="57" description="Planner target x/y/z" causality="output" variability="discrete" initial="calculated" clocks="71" unit="m"><Dimension start="3"/></Float64>
    <Float64 name="u_cmd" valueReference="60" description="Camera velocity command x/y/z" causality="output" variability="discrete" initial="calculated" clocks="71" unit="m/s"><Dimension start="3"/></Float64>
    <Int32 name="n" valueReference="63" description="n of lambda = 1/(nT) (0 without an estimate)" causality="output" variability="discrete" initial="calculated" clocks="71"/>
    <Int32 name="status" valueReference="64" description="0 waiting, 1 tracking, 2 scaled, 10-14 hold (no estimate, workspace, unreachable, singular, ill-conditioned)" causality="output" variability="discrete" initial="calculated" clocks="71"/>
    <Float64 name="e_hat" valueReference="65" description="Delay-compensated error x, camera frame (0 without an estimate); Delay-compensated error y; Delay-compensated error z" causality="output" variability="discrete" initial="calculated" clocks="71" unit="m"><Dimension start="3"/></Float64>
    <Boolean name="hold" valueReference="68" description="u = 0 this tick (status &gt;= 10)" causality="output" variability="discrete" initial="calculated" clocks="71"/>
    <Clock name="clock" valueReference="71" description="The sample clock: each activation is one tick of the model" causality="input" variability="discrete" intervalVariability="fixed" supportsFraction="true" priority="0"><Annotations><Annotation type="org.delta-cosim"><Interval parameter="period"/></Annotation></Annotations></Clock>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="57" dependencies="43 44 45 46 47 48 51 54"/>
    <Output valueReference="60" dependencies="43 44 45 46 47 48 51 54"/>
    <Output valueReference="63" dependencies="43 44 45 46 47 48"/>
    <Output valueReference="64" dependencies="43 44 45 46 47 48 51 54"/>
    <Output valueReference="65" dependencies="43 44 45 46 47 48"/>
    <Output valueReference="68" dependencies="43 44 45 46 47 48 51 54"/>
  </ModelStructure>
</fmiModelDescription>
