<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="attitude_controller" guid="{e3f57d36-3a1b-e1f4-7e96-356ac90e276f}" description="Geometric PD / PD+FF attitude controller with Luenberger or Riemannian observer (physics.md 4.5-4.7)." generationTool="delta-cosim fmu-kit" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="attitude_controller" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="N.m/rad"><BaseUnit kg="1" m="2" s="-2" rad="-1"/></Unit>
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="1/s4"><BaseUnit s="-4"/></Unit>
    <Unit name="1/s2"><BaseUnit s="-2"/></Unit>
    <Unit name="1"/>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusDiscard" description="Discarded calls"/>
    <Category name="logStatusError" description="Errors (always logged)"/>
    <Category name="logStatusFatal" description="Fatal errors (always logged)"/>
    <Category name="logAll" description="Everything else: calls that succeeded"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.001"/>
  <VendorAnnotations><Tool name="delta-cosim"><Rate period="1/1000" seconds="0.001" parameter="period"/></Tool></VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="period" valueReference="0" description="Controller period (&gt; 0); it samples on this clock whatever the communication step" causality="parameter" variability="fixed" initial="exact"> <!-- index 1 -->
      <Real start="0.001" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="mode" valueReference="1" description="0 = observer only (tau = 0), 1 = PD regulation to R_d, 2 = PD+FF tracking, 3 = PD regulation to the input R_target" causality="parameter" variability="fixed" initial="exact"> <!-- index 2 -->
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="observer" valueReference="2" description="0 = none (use omega_m), 1 = Luenberger, 2 = Riemannian" causality="parameter" variability="fixed" initial="exact"> <!-- index 3 -->
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="curvature_sign" valueReference="3" description="Sign of the curvature term of the Riemannian observer: -1 (correct), +1" causality="parameter" variability="fixed" initial="exact"> <!-- index 4 -->
      <Integer start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="feedforward" valueReference="4" description="0 = [S1] form, 1 = Lee, 2 = E67 I-scaled, 3 = E67 literal, 4 = none" causality="parameter" variability="fixed" initial="exact"> <!-- index 5 -->
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_P" valueReference="5" description="Proportional gain (&gt;= 0)" causality="parameter" variability="fixed" initial="exact"> <!-- index 6 -->
      <Real start="4.0" unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="k_D" valueReference="6" description="Derivative gain (&gt;= 0)" causality="parameter" variability="fixed" initial="exact"> <!-- index 7 -->
      <Real start="4.0" unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[1]" valueReference="7" description="Model principal moment I1 (&gt; 0)" causality="parameter" variability="fixed" initial="exact"> <!-- index 8 -->
      <Real start="0.0001125" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[2]" valueReference="8" description="Model principal moment I2 (&gt; 0)" causality="parameter" variability="fixed" initial="exact"> <!-- index 9 -->
      <Real start="0.0001125" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[3]" valueReference="9" description="Model principal moment I3 (&gt; 0)" causality="parameter" variability="fixed" initial="exact"> <!-- index 10 -->
      <Real start="0.000225" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="k_s" valueReference="10" description="Model spring towards 1 (&gt;= 0), cancelled by the control" causality="parameter" variability="fixed" initial="exact"> <!-- index 11 -->
      <Real start="0.0" unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="r_d[1]" valueReference="11" description="Regulation target R_d = exp(r_d^)" causality="parameter" variability="fixed" initial="exact"> <!-- index 12 -->
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="r_d[2]" valueReference="12" description="Regulation target R_d = exp(r_d^)" causality="parameter" variability="fixed" initial="exact"> <!-- index 13 -->
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="r_d[3]" valueReference="13" description="Regulation target R_d = exp(r_d^)" causality="parameter" variability="fixed" initial="exact"> <!-- index 14 -->
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="ref_amplitude[1]" valueReference="14" description="omega_ref[1] = A1 sin(w t)" causality="parameter" variability="fixed" initial="exact"> <!-- index 15 -->
      <Real start="0.5" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="ref_amplitude[2]" valueReference="15" description="omega_ref[2] = A2 cos(w t)" causality="parameter" variability="fixed" initial="exact"> <!-- index 16 -->
      <Real start="0.3" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="ref_amplitude[3]" valueReference="16" description="omega_ref[3] = A3" causality="parameter" variability="fixed" initial="exact"> <!-- index 17 -->
      <Real start="0.2" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="ref_frequency" valueReference="17" description="Reference angular frequency w" causality="parameter" variability="fixed" initial="exact"> <!-- index 18 -->
      <Real start="1.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="r_hat0[1]" valueReference="18" description="Initial estimate R_hat(t0) = exp(r_hat0^)" causality="parameter" variability="fixed" initial="exact"> <!-- index 19 -->
      <Real start="0.8" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="r_hat0[2]" valueReference="19" description="Initial estimate R_hat(t0) = exp(r_hat0^)" causality="parameter" variability="fixed" initial="exact"> <!-- index 20 -->
      <Real start="-0.5" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="r_hat0[3]" valueReference="20" description="Initial estimate R_hat(t0) = exp(r_hat0^)" causality="parameter" variability="fixed" initial="exact"> <!-- index 21 -->
      <Real start="0.6" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="omega_hat0[1]" valueReference="21" description="Initial estimate omega_hat(t0)" causality="parameter" variability="fixed" initial="exact"> <!-- index 22 -->
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="omega_hat0[2]" valueReference="22" description="Initial estimate omega_hat(t0)" causality="parameter" variability="fixed" initial="exact"> <!-- index 23 -->
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="omega_hat0[3]" valueReference="23" description="Initial estimate omega_hat(t0)" causality="parameter" variability="fixed" initial="exact"> <!-- index 24 -->
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="observer_substeps" valueReference="24" description="RKMK4 steps of the observer per period (&gt;= 1)" causality="parameter" variability="fixed" initial="exact"> <!-- index 25 -->
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="gains" valueReference="25" description="0 = k_P, k_D as given (K = k 1), 1 = Riccati-optimal (K = k I, physics.md §11), 2 = k_P, k_D with K = k I" causality="parameter" variability="fixed" initial="exact"> <!-- index 26 -->
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_R" valueReference="26" description="Riccati attitude weight (&gt; 0; gains = 1)" causality="parameter" variability="fixed" initial="exact"> <!-- index 27 -->
      <Real start="810000.0" unit="1/s4"/>
    </ScalarVariable>
    <ScalarVariable name="q_omega" valueReference="27" description="Riccati rate weight (&gt; 0)" causality="parameter" variability="fixed" initial="exact"> <!-- index 28 -->
      <Real start="1800.0" unit="1/s2"/>
    </ScalarVariable>
    <ScalarVariable name="r" valueReference="28" description="Riccati control weight (&gt; 0)" causality="parameter" variability="fixed" initial="exact"> <!-- index 29 -->
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="gamma" valueReference="29" description="Riccati discount (&gt;= 0)" causality="parameter" variability="fixed" initial="exact"> <!-- index 30 -->
      <Real start="0.0" unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="R_m[1,1]" valueReference="30" description="Measured attitude R_m" causality="input" variability="continuous"> <!-- index 31 -->
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_m[1,2]" valueReference="31" description="Measured attitude R_m" causality="input" variability="continuous"> <!-- index 32 -->
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_m[1,3]" valueReference="32" description="Measured attitude R_m" causality="input" variability="continuous"> <!-- index 33 -->
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_m[2,1]" valueReference="33" description="Measured attitude R_m" causality="input" variability="continuous"> <!-- index 34 -->
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_m[2,2]" valueReference="34" description="Measured attitude R_m" causality="input" variability="continuous"> <!-- index 35 -->
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_m[2,3]" valueReference="35" description="Measured attitude R_m" causality="input" variability="continuous"> <!-- index 36 -->
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_m[3,1]" valueReference="36" description="Measured attitude R_m" causality="input" variability="continuous"> <!-- index 37 -->
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_m[3,2]" valueReference="37" description="Measured attitude R_m" causality="input" variability="continuous"> <!-- index 38 -->
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_m[3,3]" valueReference="38" description="Measured attitude R_m" causality="input" variability="continuous"> <!-- index 39 -->
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="omega_m[1]" valueReference="39" description="Measured angular velocity" causality="input" variability="continuous"> <!-- index 40 -->
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="omega_m[2]" valueReference="40" description="Measured angular velocity" causality="input" variability="continuous"> <!-- index 41 -->
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="omega_m[3]" valueReference="41" description="Measured angular velocity" causality="input" variability="continuous"> <!-- index 42 -->
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="tau[1]" valueReference="50" description="Control torque, held over the step" causality="output" variability="discrete" initial="calculated"> <!-- index 43 -->
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[2]" valueReference="51" description="Control torque, held over the step" causality="output" variability="discrete" initial="calculated"> <!-- index 44 -->
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[3]" valueReference="52" description="Control torque, held over the step" causality="output" variability="discrete" initial="calculated"> <!-- index 45 -->
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="R_hat[1,1]" valueReference="53" description="Observer attitude estimate R_hat" causality="output" variability="discrete" initial="calculated"> <!-- index 46 -->
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_hat[1,2]" valueReference="54" description="Observer attitude estimate R_hat" causality="output" variability="discrete" initial="calculated"> <!-- index 47 -->
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_hat[1,3]" valueReference="55" description="Observer attitude estimate R_hat" causality="output" variability="discrete" initial="calculated"> <!-- index 48 -->
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_hat[2,1]" valueReference="56" description="Observer attitude estimate R_hat" causality="output" variability="discrete" initial="calculated"> <!-- index 49 -->
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_hat[2,2]" valueReference="57" description="Observer attitude estimate R_hat" causality="output" variability="discrete" initial="calculated"> <!-- index 50 -->
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_hat[2,3]" valueReference="58" description="Observer attitude estimate R_hat" causality="output" variability="discrete" initial="calculated"> <!-- index 51 -->
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_hat[3,1]" valueReference="59" description="Observer attitude estimate R_hat" causality="output" variability="discrete" initial="calculated"> <!-- index 52 -->
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_hat[3,2]" valueReference="60" description="Observer attitude estimate R_hat" causality="output" variability="discrete" initial="calculated"> <!-- index 53 -->
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_hat[3,3]" valueReference="61" description="Observer attitude estimate R_hat" causality="output" variability="discrete" initial="calculated"> <!-- index 54 -->
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="omega_hat[1]" valueReference="62" description="Observer angular-velocity estimate" causality="output" variability="discrete" initial="calculated"> <!-- index 55 -->
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="omega_hat[2]" valueReference="63" description="Observer angular-velocity estimate" causality="output" variability="discrete" initial="calculated"> <!-- index 56 -->
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="omega_hat[3]" valueReference="64" description="Observer angular-velocity estimate" causality="output" variability="discrete" initial="calculated"> <!-- index 57 -->
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="e_R" valueReference="65" description="Observer attitude error |log(R_m^T R_hat)|" causality="output" variability="discrete" initial="calculated"> <!-- index 58 -->
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="e_track_R" valueReference="66" description="Norm of the control attitude error e_R" causality="output" variability="discrete" initial="calculated"> <!-- index 59 -->
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="e_track_omega" valueReference="67" description="Norm of the control velocity error e_omega" causality="output" variability="discrete" initial="calculated"> <!-- index 60 -->
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="K_P_gain" valueReference="68" description="k_P in use (N.m/rad; 1/s2 per unit inertia when gains = 1, 2)" causality="output" variability="discrete" initial="calculated"> <!-- index 61 -->
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_D_gain" valueReference="69" description="k_D in use (N.m.s/rad; 1/s per unit inertia when gains = 1, 2)" causality="output" variability="discrete" initial="calculated"> <!-- index 62 -->
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="R_target[1,1]" valueReference="70" description="Regulation target of mode 3" causality="input" variability="continuous"> <!-- index 63 -->
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_target[1,2]" valueReference="71" description="Regulation target of mode 3" causality="input" variability="continuous"> <!-- index 64 -->
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_target[1,3]" valueReference="72" description="Regulation target of mode 3" causality="input" variability="continuous"> <!-- index 65 -->
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_target[2,1]" valueReference="73" description="Regulation target of mode 3" causality="input" variability="continuous"> <!-- index 66 -->
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_target[2,2]" valueReference="74" description="Regulation target of mode 3" causality="input" variability="continuous"> <!-- index 67 -->
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_target[2,3]" valueReference="75" description="Regulation target of mode 3" causality="input" variability="continuous"> <!-- index 68 -->
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_target[3,1]" valueReference="76" description="Regulation target of mode 3" causality="input" variability="continuous"> <!-- index 69 -->
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_target[3,2]" valueReference="77" description="Regulation target of mode 3" causality="input" variability="continuous"> <!-- index 70 -->
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_target[3,3]" valueReference="78" description="Regulation target of mode 3" causality="input" variability="continuous"> <!-- index 71 -->
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="43" dependencies="31 32 33 34 35 36 37 38 39 40 41 42 63 64 65 66 67 68 69 70 71"/>
      <Unknown index="44" dependencies="31 32 33 34 35 36 37 38 39 40 41 42 63 64 65 66 67 68 69 70 71"/>
      <Unknown index="45" dependencies="31 32 33 34 35 36 37 38 39 40 41 42 63 64 65 66 67 68 69 70 71"/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies="31 32 33 34 35 36 37 38 39"/>
      <Unknown index="59" dependencies="31 32 33 34 35 36 37 38 39 63 64 65 66 67 68 69 70 71"/>
      <Unknown index="60" dependencies="31 32 33 34 35 36 37 38 39 40 41 42 63 64 65 66 67 68 69 70 71"/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 63 64 65 66 67 68 69 70 71"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 63 64 65 66 67 68 69 70 71"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 63 64 65 66 67 68 69 70 71"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 63 64 65 66 67 68 69 70 71"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 63 64 65 66 67 68 69 70 71"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
