<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="visual_controller" guid="{c4bb0f7f-a64d-2267-ecda-ed358cf62f00}" description="Static/dynamic position-based visual controller with delay compensation (physics.md §6.3-§6.5)." generationTool="delta-cosim fmu-kit" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="visual_controller" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true"/>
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
  <VendorAnnotations><Tool name="delta-cosim"><Rate period="1/120" seconds="0.008333333333333333" parameter="period"/></Tool></VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="H" valueReference="0" description="Base radius, O to motor axis (physics.md §2.1)" causality="parameter" variability="fixed" initial="exact"> <!-- index 1 -->
      <Real start="0.2" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="h" valueReference="1" description="Platform radius, P to forearm joint C_i" causality="parameter" variability="fixed" initial="exact"> <!-- index 2 -->
      <Real start="0.05" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="a" valueReference="2" description="Arm (input link) length" causality="parameter" variability="fixed" initial="exact"> <!-- index 3 -->
      <Real start="0.3" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="b" valueReference="3" description="Forearm (parallelogram) length" causality="parameter" variability="fixed" initial="exact"> <!-- index 4 -->
      <Real start="0.8" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="m_p" valueReference="4" description="Platform + camera + paddle mass" causality="parameter" variability="fixed" initial="exact"> <!-- index 5 -->
      <Real start="1.0" unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="m_a" valueReference="5" description="Half of the arm mass (at A_i and B_i)" causality="parameter" variability="fixed" initial="exact"> <!-- index 6 -->
      <Real start="0.4" unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="m_b" valueReference="6" description="Half of the forearm-pair mass (at B_i and C_i)" causality="parameter" variability="fixed" initial="exact"> <!-- index 7 -->
      <Real start="0.15" unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="I_m" valueReference="7" description="Motor + gearbox + shaft inertia at the joint" causality="parameter" variability="fixed" initial="exact"> <!-- index 8 -->
      <Real start="0.01" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="b_v" valueReference="8" description="Joint viscous friction" causality="parameter" variability="fixed" initial="exact"> <!-- index 9 -->
      <Real start="0.0" unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="9" description="Gravity, along -e_z" causality="parameter" variability="fixed" initial="exact"> <!-- index 10 -->
      <Real start="9.81" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="r_b" valueReference="10" description="Forearm mass fraction at the platform end (physics.md §3.1)" causality="parameter" variability="fixed" initial="exact"> <!-- index 11 -->
      <Real start="0.5" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="eps_s" valueReference="11" description="Inverse-singularity threshold on |s_i|/(a b) (physics.md §2.6)" causality="parameter" variability="fixed" initial="exact"> <!-- index 12 -->
      <Real start="0.05" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="eps_N" valueReference="12" description="Direct-singularity threshold on |det N|/b^3" causality="parameter" variability="fixed" initial="exact"> <!-- index 13 -->
      <Real start="0.05" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="kappa_max" valueReference="13" description="Condition-number limit" causality="parameter" variability="fixed" initial="exact"> <!-- index 14 -->
      <Real start="10.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="p_star[1]" valueReference="14" description="Target ^C p* of the ball, camera frame x (initial, law 1)" causality="parameter" variability="fixed" initial="exact"> <!-- index 15 -->
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="p_star[2]" valueReference="15" description="Target ^C p*, camera frame y" causality="parameter" variability="fixed" initial="exact"> <!-- index 16 -->
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="p_star[3]" valueReference="16" description="Target ^C p*, camera frame z (depth)" causality="parameter" variability="fixed" initial="exact"> <!-- index 17 -->
      <Real start="0.35" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="law" valueReference="17" description="0 static (§6.3), 1 dynamic (§6.4)" causality="parameter" variability="fixed" initial="exact"> <!-- index 18 -->
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v_star[1]" valueReference="18" description="Relative target velocity ^C v* x (law 1)" causality="parameter" variability="fixed" initial="exact"> <!-- index 19 -->
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_star[2]" valueReference="19" description="Relative target velocity ^C v* y" causality="parameter" variability="fixed" initial="exact"> <!-- index 20 -->
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_star[3]" valueReference="20" description="Relative target velocity ^C v* z" causality="parameter" variability="fixed" initial="exact"> <!-- index 21 -->
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="n_min" valueReference="21" description="Smallest n of lambda = 1/(nT) (&gt;= 1)" causality="parameter" variability="fixed" initial="exact"> <!-- index 22 -->
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="n_max" valueReference="22" description="Largest n (&gt;= n_min)" causality="parameter" variability="fixed" initial="exact"> <!-- index 23 -->
      <Integer start="30"/>
    </ScalarVariable>
    <ScalarVariable name="v_max" valueReference="23" description="Velocity limit per axis for the n choice (&gt; 0)" causality="parameter" variability="fixed" initial="exact"> <!-- index 24 -->
      <Real start="4.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="qdot_max" valueReference="24" description="Joint speed limit for the n choice (&gt; 0)" causality="parameter" variability="fixed" initial="exact"> <!-- index 25 -->
      <Real start="25.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="latency" valueReference="25" description="Camera latency r in frames (1..=15)" causality="parameter" variability="fixed" initial="exact"> <!-- index 26 -->
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="estimator" valueReference="26" description="Ball velocity: 0 first difference, 1 alpha-beta filter" causality="parameter" variability="fixed" initial="exact"> <!-- index 27 -->
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="alpha" valueReference="27" description="Alpha-beta position gain, (0, 1]" causality="parameter" variability="fixed" initial="exact"> <!-- index 28 -->
      <Real start="0.5" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="beta" valueReference="28" description="Alpha-beta velocity gain, (0, 2)" causality="parameter" variability="fixed" initial="exact"> <!-- index 29 -->
      <Real start="0.1" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="interface" valueReference="29" description="p_f: 0 p_ref + (T/2)(v_ref + u) (§6.5), 1 p_ref + T u" causality="parameter" variability="fixed" initial="exact"> <!-- index 30 -->
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="f" valueReference="30" description="Focal length (&gt; 0)" causality="parameter" variability="fixed" initial="exact"> <!-- index 31 -->
      <Real start="800.0" unit="px"/>
    </ScalarVariable>
    <ScalarVariable name="c_x" valueReference="31" description="Principal point, column" causality="parameter" variability="fixed" initial="exact"> <!-- index 32 -->
      <Real start="320.0" unit="px"/>
    </ScalarVariable>
    <ScalarVariable name="c_y" valueReference="32" description="Principal point, row" causality="parameter" variability="fixed" initial="exact"> <!-- index 33 -->
      <Real start="240.0" unit="px"/>
    </ScalarVariable>
    <ScalarVariable name="width" valueReference="33" description="Image width (&gt; 0)" causality="parameter" variability="fixed" initial="exact"> <!-- index 34 -->
      <Real start="640.0" unit="px"/>
    </ScalarVariable>
    <ScalarVariable name="height" valueReference="34" description="Image height (&gt; 0)" causality="parameter" variability="fixed" initial="exact"> <!-- index 35 -->
      <Real start="480.0" unit="px"/>
    </ScalarVariable>
    <ScalarVariable name="ball_radius" valueReference="35" description="Ball radius rho_b (&gt; 0)" causality="parameter" variability="fixed" initial="exact"> <!-- index 36 -->
      <Real start="0.02" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="offset[1]" valueReference="36" description="Lens centre from P, ^E p_C x" causality="parameter" variability="fixed" initial="exact"> <!-- index 37 -->
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="offset[2]" valueReference="37" description="Lens centre from P, ^E p_C y" causality="parameter" variability="fixed" initial="exact"> <!-- index 38 -->
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="offset[3]" valueReference="38" description="Lens centre from P, ^E p_C z" causality="parameter" variability="fixed" initial="exact"> <!-- index 39 -->
      <Real start="-0.05" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="workspace" valueReference="39" description="Hold when p_f leaves the workspace cylinder (else reachability only)" causality="parameter" variability="fixed" initial="exact"> <!-- index 40 -->
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="workspace_radius" valueReference="40" description="Workspace cylinder radius (physics.md §2.1)" causality="parameter" variability="fixed" initial="exact"> <!-- index 41 -->
      <Real start="0.3" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="workspace_z_min" valueReference="41" description="Workspace lowest z" causality="parameter" variability="fixed" initial="exact"> <!-- index 42 -->
      <Real start="-0.95" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="workspace_z_max" valueReference="42" description="Workspace highest z" causality="parameter" variability="fixed" initial="exact"> <!-- index 43 -->
      <Real start="-0.55" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="period" valueReference="69" description="Visual period T (&gt; 0); it samples on this clock whatever the communication step" causality="parameter" variability="fixed" initial="exact"> <!-- index 44 -->
      <Real start="0.008333333333333333" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="u" valueReference="43" description="Released frame: column of the ball centre" causality="input" variability="continuous"> <!-- index 45 -->
      <Real start="0.0" unit="px"/>
    </ScalarVariable>
    <ScalarVariable name="v" valueReference="44" description="Released frame: row of the ball centre" causality="input" variability="continuous"> <!-- index 46 -->
      <Real start="0.0" unit="px"/>
    </ScalarVariable>
    <ScalarVariable name="d" valueReference="45" description="Released frame: apparent diameter" causality="input" variability="continuous"> <!-- index 47 -->
      <Real start="0.0" unit="px"/>
    </ScalarVariable>
    <ScalarVariable name="valid" valueReference="46" description="Released frame is valid" causality="input" variability="discrete"> <!-- index 48 -->
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="t_capture" valueReference="47" description="Capture time of the released frame" causality="input" variability="continuous"> <!-- index 49 -->
      <Real start="0.0" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="theta[1]" valueReference="48" description="Joint angle 1 at t_k (start: IK of home)" causality="input" variability="continuous"> <!-- index 50 -->
      <Real start="0.27373707754004495" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta[2]" valueReference="49" description="Joint angle 2 at t_k" causality="input" variability="continuous"> <!-- index 51 -->
      <Real start="0.27373707754004495" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta[3]" valueReference="50" description="Joint angle 3 at t_k" causality="input" variability="continuous"> <!-- index 52 -->
      <Real start="0.27373707754004495" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="p_ref[1]" valueReference="51" description="Planner reference position x at t_k" causality="input" variability="continuous"> <!-- index 53 -->
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="p_ref[2]" valueReference="52" description="Planner reference position y at t_k" causality="input" variability="continuous"> <!-- index 54 -->
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="p_ref[3]" valueReference="53" description="Planner reference position z at t_k" causality="input" variability="continuous"> <!-- index 55 -->
      <Real start="-0.75" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v_ref[1]" valueReference="54" description="Planner reference velocity x at t_k" causality="input" variability="continuous"> <!-- index 56 -->
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_ref[2]" valueReference="55" description="Planner reference velocity y at t_k" causality="input" variability="continuous"> <!-- index 57 -->
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_ref[3]" valueReference="56" description="Planner reference velocity z at t_k" causality="input" variability="continuous"> <!-- index 58 -->
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="p_f[1]" valueReference="57" description="Planner target x" causality="output" variability="discrete" initial="calculated"> <!-- index 59 -->
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="p_f[2]" valueReference="58" description="Planner target y" causality="output" variability="discrete" initial="calculated"> <!-- index 60 -->
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="p_f[3]" valueReference="59" description="Planner target z" causality="output" variability="discrete" initial="calculated"> <!-- index 61 -->
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="u_cmd[1]" valueReference="60" description="Camera velocity command x" causality="output" variability="discrete" initial="calculated"> <!-- index 62 -->
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="u_cmd[2]" valueReference="61" description="Camera velocity command y" causality="output" variability="discrete" initial="calculated"> <!-- index 63 -->
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="u_cmd[3]" valueReference="62" description="Camera velocity command z" causality="output" variability="discrete" initial="calculated"> <!-- index 64 -->
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="n" valueReference="63" description="n of lambda = 1/(nT) (0 without an estimate)" causality="output" variability="discrete" initial="calculated"> <!-- index 65 -->
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="status" valueReference="64" description="0 waiting, 1 tracking, 2 scaled, 10-14 hold (no estimate, workspace, unreachable, singular, ill-conditioned)" causality="output" variability="discrete" initial="calculated"> <!-- index 66 -->
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="e_hat[1]" valueReference="65" description="Delay-compensated error x, camera frame (0 without an estimate)" causality="output" variability="discrete" initial="calculated"> <!-- index 67 -->
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="e_hat[2]" valueReference="66" description="Delay-compensated error y" causality="output" variability="discrete" initial="calculated"> <!-- index 68 -->
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="e_hat[3]" valueReference="67" description="Delay-compensated error z" causality="output" variability="discrete" initial="calculated"> <!-- index 69 -->
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="hold" valueReference="68" description="u = 0 this tick (status &gt;= 10)" causality="output" variability="discrete" initial="calculated"> <!-- index 70 -->
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="59" dependencies="45 46 47 48 49 50 51 52 53 54 55 56 57 58"/>
      <Unknown index="60" dependencies="45 46 47 48 49 50 51 52 53 54 55 56 57 58"/>
      <Unknown index="61" dependencies="45 46 47 48 49 50 51 52 53 54 55 56 57 58"/>
      <Unknown index="62" dependencies="45 46 47 48 49 50 51 52 53 54 55 56 57 58"/>
      <Unknown index="63" dependencies="45 46 47 48 49 50 51 52 53 54 55 56 57 58"/>
      <Unknown index="64" dependencies="45 46 47 48 49 50 51 52 53 54 55 56 57 58"/>
      <Unknown index="65" dependencies="45 46 47 48 49 50 51 52"/>
      <Unknown index="66" dependencies="45 46 47 48 49 50 51 52 53 54 55 56 57 58"/>
      <Unknown index="67" dependencies="45 46 47 48 49 50 51 52"/>
      <Unknown index="68" dependencies="45 46 47 48 49 50 51 52"/>
      <Unknown index="69" dependencies="45 46 47 48 49 50 51 52"/>
      <Unknown index="70" dependencies="45 46 47 48 49 50 51 52 53 54 55 56 57 58"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58"/>
      <Unknown index="67" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52"/>
      <Unknown index="68" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52"/>
      <Unknown index="69" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52"/>
      <Unknown index="70" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
