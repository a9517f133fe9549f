<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="hit_controller" instantiationToken="{973f872d-d536-4a08-80d6-8a11aa82d0d1}" description="Hit mode of the visual controller at 120 Hz: predict, solve and plan the paddle hit (physics.md §9.4)." generationTool="delta-cosim fmu-kit" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="hit_controller" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true" hasEventMode="true" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false"/>
  <ScheduledExecution modelIdentifier="hit_controller" canGetAndSetFMUState="false" canSerializeFMUState="false"/>
  <UnitDefinitions>
    <Unit name="px"/>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="1"/>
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
  <DefaultExperiment startTime="0.0" stopTime="1.0" stepSize="0.008333333333333333"/>
  <ModelVariables>
    <Float64 name="time" valueReference="63" description="Simulation time" causality="independent" variability="continuous"/>
    <Float64 name="f" valueReference="0" description="Focal length (&gt; 0)" causality="parameter" variability="fixed" initial="exact" start="800.0" unit="px"/>
    <Float64 name="c_x" valueReference="1" description="Principal point, column" causality="parameter" variability="fixed" initial="exact" start="320.0" unit="px"/>
    <Float64 name="c_y" valueReference="2" description="Principal point, row" causality="parameter" variability="fixed" initial="exact" start="240.0" unit="px"/>
    <Float64 name="width" valueReference="3" description="Image width (&gt; 0)" causality="parameter" variability="fixed" initial="exact" start="640.0" unit="px"/>
    <Float64 name="height" valueReference="4" description="Image height (&gt; 0)" causality="parameter" variability="fixed" initial="exact" start="480.0" unit="px"/>
    <Float64 name="ball_radius" valueReference="5" description="Ball radius rho_b (&gt; 0)" causality="parameter" variability="fixed" initial="exact" start="0.02" unit="m"/>
    <Float64 name="offset" valueReference="6" description="Lens centre from P, ^E p_C x/y/z" causality="parameter" variability="fixed" initial="exact" start="0.0 0.0 -0.05" unit="m"><Dimension start="3"/></Float64>
    <Float64 name="x_h" valueReference="9" description="Hit plane x = x_h, crossed by the ball in -x" causality="parameter" variability="fixed" initial="exact" start="0.3" unit="m"/>
    <Float64 name="p_L" valueReference="10" description="Landing point x/y/z (on the plane z = p_L z)" causality="parameter" variability="fixed" initial="exact" start="2.0 -0.2 -1.25" unit="m"><Dimension start="3"/></Float64>
    <Float64 name="t_L" valueReference="13" description="Flight time from the hit to the landing point (&gt; 0)" causality="parameter" variability="fixed" initial="exact" start="0.35" unit="s"/>
    <Float64 name="e_n" valueReference="14" description="Paddle normal restitution (in [0, 1])" causality="parameter" variability="fixed" initial="exact" start="0.85" unit="1"/>
    <Float64 name="p_pad" valueReference="15" description="Paddle centre offset from the platform x/y/z" causality="parameter" variability="fixed" initial="exact" start="0.1 0.0 -0.15" unit="m"><Dimension start="3"/></Float64>
    <Float64 name="R_pad" valueReference="18" description="Paddle disc radius (&gt; 0)" causality="parameter" variability="fixed" initial="exact" start="0.075" unit="m"/>
    <Float64 name="v_max" valueReference="19" description="Per-axis limit of |V_h| (&gt; 0)" causality="parameter" variability="fixed" initial="exact" start="4.0" unit="m/s"/>
    <Float64 name="a_lim" valueReference="20" description="Acceleration limit; cubic ends &lt;= a_lim/2 (&gt; 0)" causality="parameter" variability="fixed" initial="exact" start="20.0" unit="m/s2"/>
    <Int32 name="velocity" valueReference="21" description="Ball velocity estimate: 0 second order (§9.4), 1 first difference" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Float64 name="u" valueReference="22" description="Released frame: column of the ball centre" causality="input" variability="continuous" start="0.0" unit="px"/>
    <Float64 name="v" valueReference="23" description="Released frame: row of the ball centre" causality="input" variability="continuous" start="0.0" unit="px"/>
    <Float64 name="d" valueReference="24" description="Released frame: apparent diameter" causality="input" variability="continuous" start="0.0" unit="px"/>
    <Boolean name="valid" valueReference="25" description="Released frame is valid" causality="input" variability="discrete" start="false"/>
    <Float64 name="t_capture" valueReference="26" description="Capture time of the released frame" causality="input" variability="continuous" start="0.0" unit="s"/>
    <Float64 name="P" valueReference="27" description="Platform position FK(theta) x/y/z at t_k" causality="input" variability="continuous" start="0.0 0.0 -0.75" unit="m"><Dimension start="3"/></Float64>
    <Float64 name="p_ref" valueReference="30" description="Planner reference position x/y/z at t_k" causality="input" variability="continuous" start="0.0 0.0 -0.75" unit="m"><Dimension start="3"/></Float64>
    <Float64 name="v_ref" valueReference="33" description="Planner reference velocity x/y/z at t_k" causality="input" variability="continuous" start="0.0 0.0 0.0" unit="m/s"><Dimension start="3"/></Float64>
    <Float64 name="p_f" valueReference="36" description="Planner target x/y/z" causality="output" variability="discrete" initial="calculated" clocks="64" unit="m"><Dimension start="3"/></Float64>
    <Float64 name="u_cmd" valueReference="39" description="Velocity command x/y/z" causality="output" variability="discrete" initial="calculated" clocks="64" unit="m/s"><Dimension start="3"/></Float64>
    <Int32 name="phase" valueReference="42" description="0 waiting, 1 approach, 2 committed, 3 stop" causality="output" variability="discrete" initial="calculated" clocks="64"/>
    <Int32 name="no_hit" valueReference="43" description="Why this tick&apos;s plan was rejected: 0 it was not, 1-9 Infeasible::code" causality="output" variability="discrete" initial="calculated" clocks="64"/>
    <Float64 name="t_hit" valueReference="44" description="Predicted hit time of the plan in force (-1 without)" causality="output" variability="discrete" initial="calculated" clocks="64" unit="s"/>
    <Float64 name="P_hit" valueReference="45" description="Platform position at the hit x/y/z" causality="output" variability="discrete" initial="calculated" clocks="64" unit="m"><Dimension start="3"/></Float64>
    <Float64 name="V_hit" valueReference="48" description="Paddle velocity at the hit x/y/z" causality="output" variability="discrete" initial="calculated" clocks="64" unit="m/s"><Dimension start="3"/></Float64>
    <Float64 name="n_p" valueReference="51" description="Paddle normal at the hit x/y/z" causality="output" variability="discrete" initial="calculated" clocks="64" unit="1"><Dimension start="3"/></Float64>
    <Float64 name="R_d" valueReference="54" description="Paddle attitude at the hit" causality="output" variability="discrete" initial="calculated" clocks="64" unit="1"><Dimension start="3"/><Dimension start="3"/></Float64>
    <Clock name="clock" valueReference="64" description="The sample clock: each activation is one tick of the model" causality="input" variability="discrete" intervalVariability="constant" intervalDecimal="0.008333333333333333" supportsFraction="true" resolution="120" intervalCounter="1" priority="0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="36" dependencies="22 23 24 25 26 27 30 33"/>
    <Output valueReference="39" dependencies="22 23 24 25 26 27 30 33"/>
    <Output valueReference="42" dependencies="22 23 24 25 26 27 30 33"/>
    <Output valueReference="43" dependencies="22 23 24 25 26 27 30 33"/>
    <Output valueReference="44" dependencies="22 23 24 25 26 27 30 33"/>
    <Output valueReference="45" dependencies="22 23 24 25 26 27 30 33"/>
    <Output valueReference="48" dependencies="22 23 24 25 26 27 30 33"/>
    <Output valueReference="51" dependencies="22 23 24 25 26 27 30 33"/>
    <Output valueReference="54" dependencies="22 23 24 25 26 27 30 33"/>
  </ModelStructure>
</fmiModelDescription>
