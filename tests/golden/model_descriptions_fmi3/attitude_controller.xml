<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="attitude_controller" instantiationToken="{3ab67b60-636c-de55-06ab-5586d73524e8}" description="Geometric PD / PD+FF attitude controller with Luenberger or Riemannian observer (physics.md 4.5-4.7)." generationTool="delta-cosim fmu-kit" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="attitude_controller" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true" hasEventMode="true" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false"/>
  <ScheduledExecution modelIdentifier="attitude_controller" canGetAndSetFMUState="false" canSerializeFMUState="false"/>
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
  <ModelVariables>
    <Float64 name="time" valueReference="79" description="Simulation time" causality="independent" variability="continuous"/>
    <Float64 name="period" valueReference="0" description="Controller period (&gt; 0); it samples on this clock whatever the communication step" causality="parameter" variability="fixed" initial="exact" start="0.001" unit="s"/>
    <Int32 name="mode" valueReference="1" description="0 = observer only (tau = 0), 1 = PD regulation to R_d, 2 = PD+FF tracking, 3 = PD regulation to the input R_target" causality="parameter" variability="fixed" initial="exact" start="2"/>
    <Int32 name="observer" valueReference="2" description="0 = none (use omega_m), 1 = Luenberger, 2 = Riemannian" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Int32 name="curvature_sign" valueReference="3" description="Sign of the curvature term of the Riemannian observer: -1 (correct), +1" causality="parameter" variability="fixed" initial="exact" start="-1"/>
    <Int32 name="feedforward" valueReference="4" description="0 = [S1] form, 1 = Lee, 2 = E67 I-scaled, 3 = E67 literal, 4 = none" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Float64 name="k_P" valueReference="5" description="Proportional gain (&gt;= 0)" causality="parameter" variability="fixed" initial="exact" start="4.0" unit="N.m/rad"/>
    <Float64 name="k_D" valueReference="6" description="Derivative gain (&gt;= 0)" causality="parameter" variability="fixed" initial="exact" start="4.0" unit="N.m.s/rad"/>
    <Float64 name="inertia" valueReference="7" description="Model principal moment Ii (&gt; 0)" causality="parameter" variability="fixed" initial="exact" start="0.0001125 0.0001125 0.000225" unit="kg.m2"><Dimension start="3"/></Float64>
    <Float64 name="k_s" valueReference="10" description="Model spring towards 1 (&gt;= 0), cancelled by the control" causality="parameter" variability="fixed" initial="exact" start="0.0" unit="N.m/rad"/>
    <Float64 name="r_d" valueReference="11" description="Regulation target R_d = exp(r_d^)" causality="parameter" variability="fixed" initial="exact" start="0.0 0.0 0.0" unit="rad"><Dimension start="3"/></Float64>
    <Float64 name="ref_amplitude" valueReference="14" description="omega_ref[1] = A1 sin(w t); omega_ref[2] = A2 cos(w t); omega_ref[3] = A3" causality="parameter" variability="fixed" initial="exact" start="0.5 0.3 0.2" unit="rad/s"><Dimension start="3"/></Float64>
    <Float64 name="ref_frequency" valueReference="17" description="Reference angular frequency w" causality="parameter" variability="fixed" initial="exact" start="1.0" unit="rad/s"/>
    <Float64 name="r_hat0" valueReference="18" description="Initial estimate R_hat(t0) = exp(r_hat0^)" causality="parameter" variability="fixed" initial="exact" start="0.8 -0.5 0.6" unit="rad"><Dimension start="3"/></Float64>
    <Float64 name="omega_hat0" valueReference="21" description="Initial estimate omega_hat(t0)" causality="parameter" variability="fixed" initial="exact" start="0.0 0.0 0.0" unit="rad/s"><Dimension start="3"/></Float64>
    <Int32 name="observer_substeps" valueReference="24" description="RKMK4 steps of the observer per period (&gt;= 1)" causality="parameter" variability="fixed" initial="exact" start="1"/>
    <Int32 name="gains" valueReference="25" description="0 = k_P, k_D as given (K = k 1), 1 = Riccati-optimal (K = k I, physics.md §11), 2 = k_P, k_D with K = k I" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Float64 name="q_R" valueReference="26" description="Riccati attitude weight (&gt; 0; gains = 1)" causality="parameter" variability="fixed" initial="exact" start="810000.0" unit="1/s4"/>
    <Float64 name="q_omega" valueReference="27" description="Riccati rate weight (&gt; 0)" causality="parameter" variability="fixed" initial="exact" start="1800.0" unit="1/s2"/>
    <Float64 name="r" valueReference="28" description="Riccati control weight (&gt; 0)" causality="parameter" variability="fixed" initial="exact" start="1.0" unit="1"/>
    <Float64 name="gamma" valueReference="29" description="Riccati discount (&gt;= 0)" causality="parameter" variability="fixed" initial="exact" start="0.0" unit="1/s"/>
    <Float64 name="R_m" valueReference="30" description="Measured attitude R_m" causality="input" variability="continuous" start="1.0 0.0 0.0 0.0 1.0 0.0 0.0 0.0 1.0" unit="1"><Dimension start="3"/><Dimension start="3"/></Float64>
    <Float64 name="omega_m" valueReference="39" description="Measured angular velocity" causality="input" variability="continuous" start="0.0 0.0 0.0" unit="rad/s"><Dimension start="3"/></Float64>
    <Float64 name="tau" valueReference="50" description="Control torque, held over the step" causality="output" variability="discrete" initial="calculated" clocks="80" unit="N.m"><Dimension start="3"/></Float64>
    <Float64 name="R_hat" valueReference="53" description="Observer attitude estimate R_hat" causality="output" variability="discrete" initial="calculated" clocks="80" unit="1"><Dimension start="3"/><Dimension start="3"/></Float64>
    <Float64 name="omega_hat" valueReference="62" description="Observer angular-velocity estimate" causality="output" variability="discrete" initial="calculated" clocks="80" unit="rad/s"><Dimension start="3"/></Float64>
    <Float64 name="e_R" valueReference="65" description="Observer attitude error |log(R_m^T R_hat)|" causality="output" variability="discrete" initial="calculated" clocks="80" unit="rad"/>
    <Float64 name="e_track_R" valueReference="66" description="Norm of the control attitude error e_R" causality="output" variability="discrete" initial="calculated" clocks="80" unit="rad"/>
    <Float64 name="e_track_omega" valueReference="67" description="Norm of the control velocity error e_omega" causality="output" variability="discrete" initial="calculated" clocks="80" unit="rad/s"/>
    <Float64 name="K_P_gain" valueReference="68" description="k_P in use (N.m/rad; 1/s2 per unit inertia when gains = 1, 2)" causality="output" variability="discrete" initial="calculated" clocks="80"/>
    <Float64 name="K_D_gain" valueReference="69" description="k_D in use (N.m.s/rad; 1/s per unit inertia when gains = 1, 2)" causality="output" variability="discrete" initial="calculated" clocks="80"/>
    <Float64 name="R_target" valueReference="70" description="Regulation target of mode 3" causality="input" variability="continuous" start="1.0 0.0 0.0 0.0 1.0 0.0 0.0 0.0 1.0" unit="1"><Dimension start="3"/><Dimension start="3"/></Float64>
    <Clock name="clock" valueReference="80" description="The sample clock: each activation is one tick of the model" causality="input" variability="discrete" intervalVariability="fixed" supportsFraction="true" priority="0"><Annotations><Annotation type="org.delta-cosim"><Interval parameter="period"/></Annotation></Annotations></Clock>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="50" dependencies="30 39 70"/>
    <Output valueReference="53" dependencies=""/>
    <Output valueReference="62" dependencies=""/>
    <Output valueReference="65" dependencies="30"/>
    <Output valueReference="66" dependencies="30 70"/>
    <Output valueReference="67" dependencies="30 39 70"/>
    <Output valueReference="68" dependencies=""/>
    <Output valueReference="69" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
