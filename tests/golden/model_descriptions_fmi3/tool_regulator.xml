<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="tool_regulator" instantiationToken="{642e9faf-c48d-14c7-ea6b-64c7ddd83fb6}" description="Delta tool regulation at 2 kHz, free (E47) or on a safety sphere (E50-E51, physics.md §10)." generationTool="delta-cosim fmu-kit" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="tool_regulator" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true" hasEventMode="true" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false"/>
  <ScheduledExecution modelIdentifier="tool_regulator" canGetAndSetFMUState="false" canSerializeFMUState="false"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="1"/>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="J"><BaseUnit kg="1" m="2" s="-2"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusDiscard" description="Discarded calls"/>
    <Category name="logStatusError" description="Errors (always logged)"/>
    <Category name="logStatusFatal" description="Fatal errors (always logged)"/>
    <Category name="logAll" description="Everything else: calls that succeeded"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="2.0" stepSize="0.0005"/>
  <ModelVariables>
    <Float64 name="time" valueReference="39" description="Simulation time" causality="independent" variability="continuous"/>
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
    <Int32 name="law" valueReference="11" description="0 free (E47), 1 on the safety surface (E50-E51 with P_N)" causality="parameter" variability="fixed" initial="exact" start="1"/>
    <Float64 name="x_d" valueReference="12" description="Target x (physics.md §10: x_b, on the bowl); Target y; Target z" causality="parameter" variability="fixed" initial="exact" start="0.1 0.15 -0.7070714214271425" unit="m"><Dimension start="3"/></Float64>
    <Float64 name="k_x" valueReference="15" description="Tool stiffness (&gt; 0)" causality="parameter" variability="fixed" initial="exact" start="200.0" unit="N/m"/>
    <Float64 name="k" valueReference="16" description="Damping (&gt;= 0)" causality="parameter" variability="fixed" initial="exact" start="20.0" unit="1/s"/>
    <Float64 name="c_S" valueReference="17" description="Safety-sphere centre x/y/z" causality="parameter" variability="fixed" initial="exact" start="0.0 0.0 -0.35" unit="m"><Dimension start="3"/></Float64>
    <Float64 name="rho_S" valueReference="20" description="Safety-sphere radius (&gt; 0)" causality="parameter" variability="fixed" initial="exact" start="0.4" unit="m"/>
    <Boolean name="baumgarte" valueReference="21" description="Baumgarte term of the sampled law on (law 1)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="omega_c" valueReference="22" description="Baumgarte natural frequency (&gt; 0)" causality="parameter" variability="fixed" initial="exact" start="200.0" unit="rad/s"/>
    <Float64 name="zeta_c" valueReference="23" description="Baumgarte damping ratio (&gt;= 0)" causality="parameter" variability="fixed" initial="exact" start="1.0" unit="1"/>
    <Float64 name="theta" valueReference="24" description="Joint angle 1 (start: IK of home); Joint angle 2; Joint angle 3" causality="input" variability="continuous" start="0.27373707754004495 0.27373707754004495 0.27373707754004495" unit="rad"><Dimension start="3"/></Float64>
    <Float64 name="dtheta" valueReference="27" description="Joint rate i" causality="input" variability="continuous" start="0.0 0.0 0.0" unit="rad/s"><Dimension start="3"/></Float64>
    <Float64 name="tau" valueReference="30" description="Joint torque command 1, held over the step; Joint torque command 2; Joint torque command 3" causality="output" variability="discrete" initial="calculated" clocks="40" unit="N.m"><Dimension start="3"/></Float64>
    <Float64 name="P" valueReference="33" description="Tool position FK(theta) x/y/z" causality="output" variability="discrete" initial="calculated" clocks="40" unit="m"><Dimension start="3"/></Float64>
    <Float64 name="error" valueReference="36" description="Distance |P - x_d| to the target" causality="output" variability="discrete" initial="calculated" clocks="40" unit="m"/>
    <Float64 name="Phi" valueReference="37" description="Surface residual |P - c_S| - rho_S" causality="output" variability="discrete" initial="calculated" clocks="40" unit="m"/>
    <Float64 name="energy" valueReference="38" description="E = dtheta&apos;M dtheta/2 + k_x|P - x_d|^2/2 (E49)" causality="output" variability="discrete" initial="calculated" clocks="40" unit="J"/>
    <Clock name="clock" valueReference="40" description="The sample clock: each activation is one tick of the model" causality="input" variability="discrete" intervalVariability="constant" intervalDecimal="0.0005" supportsFraction="true" resolution="2000" intervalCounter="1" priority="0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="30" dependencies="24 27"/>
    <Output valueReference="33" dependencies="24"/>
    <Output valueReference="36" dependencies="24"/>
    <Output valueReference="37" dependencies="24"/>
    <Output valueReference="38" dependencies="24 27"/>
  </ModelStructure>
</fmiModelDescription>
