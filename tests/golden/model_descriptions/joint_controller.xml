<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="joint_controller" guid="{f594d10d-06c5-06e9-575b-97c63e9b6694}" description="Delta joint controller at 2 kHz: computed-torque feed-forward + PD with saturation (physics.md §7)." generationTool="delta-cosim fmu-kit" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="joint_controller" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true"/>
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
  <VendorAnnotations><Tool name="delta-cosim"><Rate period="1/2000" seconds="0.0005"/></Tool></VendorAnnotations>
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
    <ScalarVariable name="K_p" valueReference="11" description="Proportional gain (physics.md §7)" causality="parameter" variability="fixed" initial="exact"> <!-- index 12 -->
      <Real start="600.0" unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="K_d" valueReference="12" description="Derivative gain" causality="parameter" variability="fixed" initial="exact"> <!-- index 13 -->
      <Real start="20.0" unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max" valueReference="13" description="Joint torque limit (saturation)" causality="parameter" variability="fixed" initial="exact"> <!-- index 14 -->
      <Real start="40.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="feedforward" valueReference="14" description="Computed-torque feed-forward on" causality="parameter" variability="fixed" initial="exact"> <!-- index 15 -->
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="t0" valueReference="15" description="Segment start time" causality="input" variability="continuous"> <!-- index 16 -->
      <Real start="0.0" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="duration" valueReference="16" description="Segment duration T (&gt; 0)" causality="input" variability="continuous"> <!-- index 17 -->
      <Real start="0.008333333333333333" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="p_i[1]" valueReference="17" description="Segment initial position x" causality="input" variability="continuous"> <!-- index 18 -->
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="p_i[2]" valueReference="18" description="Segment initial position y" causality="input" variability="continuous"> <!-- index 19 -->
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="p_i[3]" valueReference="19" description="Segment initial position z" causality="input" variability="continuous"> <!-- index 20 -->
      <Real start="-0.75" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v_i[1]" valueReference="20" description="Segment initial velocity x" causality="input" variability="continuous"> <!-- index 21 -->
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_i[2]" valueReference="21" description="Segment initial velocity y" causality="input" variability="continuous"> <!-- index 22 -->
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_i[3]" valueReference="22" description="Segment initial velocity z" causality="input" variability="continuous"> <!-- index 23 -->
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="a_m[1]" valueReference="23" description="Segment peak acceleration x" causality="input" variability="continuous"> <!-- index 24 -->
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="a_m[2]" valueReference="24" description="Segment peak acceleration y" causality="input" variability="continuous"> <!-- index 25 -->
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="a_m[3]" valueReference="25" description="Segment peak acceleration z" causality="input" variability="continuous"> <!-- index 26 -->
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="theta_m[1]" valueReference="26" description="Measured joint angle 1 (start: IK of home)" causality="input" variability="continuous"> <!-- index 27 -->
      <Real start="0.27373707754004495" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta_m[2]" valueReference="27" description="Measured joint angle 2" causality="input" variability="continuous"> <!-- index 28 -->
      <Real start="0.27373707754004495" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta_m[3]" valueReference="28" description="Measured joint angle 3" causality="input" variability="continuous"> <!-- index 29 -->
      <Real start="0.27373707754004495" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="dtheta_m[1]" valueReference="29" description="Measured joint rate 1" causality="input" variability="continuous"> <!-- index 30 -->
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="dtheta_m[2]" valueReference="30" description="Measured joint rate 2" causality="input" variability="continuous"> <!-- index 31 -->
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="dtheta_m[3]" valueReference="31" description="Measured joint rate 3" causality="input" variability="continuous"> <!-- index 32 -->
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="tau[1]" valueReference="32" description="Joint torque command 1, held over the step" causality="output" variability="discrete" initial="calculated"> <!-- index 33 -->
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[2]" valueReference="33" description="Joint torque command 2" causality="output" variability="discrete" initial="calculated"> <!-- index 34 -->
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[3]" valueReference="34" description="Joint torque command 3" causality="output" variability="discrete" initial="calculated"> <!-- index 35 -->
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="P_d[1]" valueReference="35" description="Desired platform position x (segment at t)" causality="output" variability="discrete" initial="calculated"> <!-- index 36 -->
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="P_d[2]" valueReference="36" description="Desired platform position y" causality="output" variability="discrete" initial="calculated"> <!-- index 37 -->
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="P_d[3]" valueReference="37" description="Desired platform position z" causality="output" variability="discrete" initial="calculated"> <!-- index 38 -->
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="theta_d[1]" valueReference="38" description="Desired joint angle 1 = IK(P_d)" causality="output" variability="discrete" initial="calculated"> <!-- index 39 -->
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta_d[2]" valueReference="39" description="Desired joint angle 2" causality="output" variability="discrete" initial="calculated"> <!-- index 40 -->
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta_d[3]" valueReference="40" description="Desired joint angle 3" causality="output" variability="discrete" initial="calculated"> <!-- index 41 -->
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="saturated" valueReference="41" description="Some |tau_i| reached tau_max" causality="output" variability="discrete" initial="calculated"> <!-- index 42 -->
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="33" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="34" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="35" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="36" dependencies="16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="37" dependencies="16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="38" dependencies="16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="39" dependencies="16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="40" dependencies="16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="41" dependencies="16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="42" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
