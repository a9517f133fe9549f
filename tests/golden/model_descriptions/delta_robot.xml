<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="delta_robot" guid="{5282f1cc-f408-1848-106e-540a34ffaac7}" description="Delta robot plant (physics.md §2-§3): RK4 forward dynamics, FK outputs, singularity flags." generationTool="delta-cosim fmu-kit" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="delta_robot" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="1"/>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="J"><BaseUnit kg="1" m="2" s="-2"/></Unit>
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
    <ScalarVariable name="P0[1]" valueReference="11" description="Initial platform position x (theta0 = IK(P0))" causality="parameter" variability="fixed" initial="exact"> <!-- index 12 -->
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="P0[2]" valueReference="12" description="Initial platform position y" causality="parameter" variability="fixed" initial="exact"> <!-- index 13 -->
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="P0[3]" valueReference="13" description="Initial platform position z" causality="parameter" variability="fixed" initial="exact"> <!-- index 14 -->
      <Real start="-0.75" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="max_step" valueReference="14" description="Largest RK4 sub-step (physics.md §3.4)" causality="parameter" variability="fixed" initial="exact"> <!-- index 15 -->
      <Real start="0.00016666666666666666" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="hard_stops" valueReference="15" description="Inelastic joint hard stops on (physics.md §3.4)" causality="parameter" variability="fixed" initial="exact"> <!-- index 16 -->
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="theta_min" valueReference="16" description="Lower hard stop" causality="parameter" variability="fixed" initial="exact"> <!-- index 17 -->
      <Real start="-1.2" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta_max" valueReference="17" description="Upper hard stop" causality="parameter" variability="fixed" initial="exact"> <!-- index 18 -->
      <Real start="1.55" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="eps_s" valueReference="18" description="Inverse-singularity threshold on |s_i|/(a b) (physics.md §2.6)" causality="parameter" variability="fixed" initial="exact"> <!-- index 19 -->
      <Real start="0.05" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="eps_N" valueReference="19" description="Direct-singularity threshold on |det N|/b^3" causality="parameter" variability="fixed" initial="exact"> <!-- index 20 -->
      <Real start="0.05" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="kappa_max" valueReference="20" description="Condition-number limit" causality="parameter" variability="fixed" initial="exact"> <!-- index 21 -->
      <Real start="10.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="tau[1]" valueReference="21" description="Joint torque 1, held over the step" causality="input" variability="continuous"> <!-- index 22 -->
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[2]" valueReference="22" description="Joint torque 2" causality="input" variability="continuous"> <!-- index 23 -->
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[3]" valueReference="23" description="Joint torque 3" causality="input" variability="continuous"> <!-- index 24 -->
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext[1]" valueReference="24" description="External force on the platform x, held" causality="input" variability="continuous"> <!-- index 25 -->
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext[2]" valueReference="25" description="External force on the platform y" causality="input" variability="continuous"> <!-- index 26 -->
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext[3]" valueReference="26" description="External force on the platform z" causality="input" variability="continuous"> <!-- index 27 -->
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="theta[1]" valueReference="27" description="Joint angle 1" causality="output" variability="continuous" initial="calculated"> <!-- index 28 -->
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta[2]" valueReference="28" description="Joint angle 2" causality="output" variability="continuous" initial="calculated"> <!-- index 29 -->
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta[3]" valueReference="29" description="Joint angle 3" causality="output" variability="continuous" initial="calculated"> <!-- index 30 -->
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="dtheta[1]" valueReference="30" description="Joint rate 1" causality="output" variability="continuous" initial="calculated"> <!-- index 31 -->
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="dtheta[2]" valueReference="31" description="Joint rate 2" causality="output" variability="continuous" initial="calculated"> <!-- index 32 -->
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="dtheta[3]" valueReference="32" description="Joint rate 3" causality="output" variability="continuous" initial="calculated"> <!-- index 33 -->
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="P[1]" valueReference="33" description="Platform position x = FK(theta)" causality="output" variability="continuous" initial="calculated"> <!-- index 34 -->
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="P[2]" valueReference="34" description="Platform position y" causality="output" variability="continuous" initial="calculated"> <!-- index 35 -->
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="P[3]" valueReference="35" description="Platform position z" causality="output" variability="continuous" initial="calculated"> <!-- index 36 -->
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dP[1]" valueReference="36" description="Platform velocity x = (J dtheta)_1" causality="output" variability="continuous" initial="calculated"> <!-- index 37 -->
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="dP[2]" valueReference="37" description="Platform velocity y" causality="output" variability="continuous" initial="calculated"> <!-- index 38 -->
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="dP[3]" valueReference="38" description="Platform velocity z" causality="output" variability="continuous" initial="calculated"> <!-- index 39 -->
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="kappa" valueReference="39" description="Condition number of J" causality="output" variability="continuous" initial="calculated"> <!-- index 40 -->
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="singular" valueReference="40" description="Inverse or direct singularity flag, or kappa &gt; kappa_max" causality="output" variability="discrete" initial="calculated"> <!-- index 41 -->
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="energy" valueReference="41" description="Total energy T + V" causality="output" variability="continuous" initial="calculated"> <!-- index 42 -->
      <Real unit="J"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
      <Unknown index="30" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
      <Unknown index="31" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
      <Unknown index="32" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
      <Unknown index="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
