<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="rigid_body" guid="{79f683e9-eacb-f734-805c-dd200bb7b287}" description="Rigid body on SO(3) with a torsion spring, RKMK4 or Lie-Euler (physics.md 4.2-4.3)." generationTool="delta-cosim fmu-kit" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="rigid_body" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="N.m/rad"><BaseUnit kg="1" m="2" s="-2" rad="-1"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="1"/>
    <Unit name="J"><BaseUnit kg="1" m="2" s="-2"/></Unit>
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
    <ScalarVariable name="inertia[1]" valueReference="0" description="Principal moment I1 (&gt; 0)" causality="parameter" variability="fixed" initial="exact"> <!-- index 1 -->
      <Real start="0.0001125" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[2]" valueReference="1" description="Principal moment I2 (&gt; 0)" causality="parameter" variability="fixed" initial="exact"> <!-- index 2 -->
      <Real start="0.0001125" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[3]" valueReference="2" description="Principal moment I3 (&gt; 0)" causality="parameter" variability="fixed" initial="exact"> <!-- index 3 -->
      <Real start="0.000225" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="k_s" valueReference="3" description="Torsion spring towards R_n = 1 (&gt;= 0)" causality="parameter" variability="fixed" initial="exact"> <!-- index 4 -->
      <Real start="0.0" unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="r0[1]" valueReference="4" description="Initial attitude R(t0) = exp(r0^)" causality="parameter" variability="fixed" initial="exact"> <!-- index 5 -->
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="r0[2]" valueReference="5" description="Initial attitude R(t0) = exp(r0^)" causality="parameter" variability="fixed" initial="exact"> <!-- index 6 -->
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="r0[3]" valueReference="6" description="Initial attitude R(t0) = exp(r0^)" causality="parameter" variability="fixed" initial="exact"> <!-- index 7 -->
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="omega0[1]" valueReference="7" description="Initial body angular velocity" causality="parameter" variability="fixed" initial="exact"> <!-- index 8 -->
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="omega0[2]" valueReference="8" description="Initial body angular velocity" causality="parameter" variability="fixed" initial="exact"> <!-- index 9 -->
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="omega0[3]" valueReference="9" description="Initial body angular velocity" causality="parameter" variability="fixed" initial="exact"> <!-- index 10 -->
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="integrator" valueReference="10" description="0 = RKMK4, 1 = Lie-Euler" causality="parameter" variability="fixed" initial="exact"> <!-- index 11 -->
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="reorthonormalize" valueReference="11" description="One Björck step after each internal step" causality="parameter" variability="fixed" initial="exact"> <!-- index 12 -->
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="max_step" valueReference="12" description="Largest internal step (&gt; 0)" causality="parameter" variability="fixed" initial="exact"> <!-- index 13 -->
      <Real start="0.001" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="tau[1]" valueReference="20" description="Applied torque, body frame" causality="input" variability="continuous"> <!-- index 14 -->
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[2]" valueReference="21" description="Applied torque, body frame" causality="input" variability="continuous"> <!-- index 15 -->
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[3]" valueReference="22" description="Applied torque, body frame" causality="input" variability="continuous"> <!-- index 16 -->
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="R[1,1]" valueReference="30" description="Attitude R (body to world), row-major" causality="output" variability="continuous" initial="calculated"> <!-- index 17 -->
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R[1,2]" valueReference="31" description="Attitude R (body to world), row-major" causality="output" variability="continuous" initial="calculated"> <!-- index 18 -->
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R[1,3]" valueReference="32" description="Attitude R (body to world), row-major" causality="output" variability="continuous" initial="calculated"> <!-- index 19 -->
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R[2,1]" valueReference="33" description="Attitude R (body to world), row-major" causality="output" variability="continuous" initial="calculated"> <!-- index 20 -->
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R[2,2]" valueReference="34" description="Attitude R (body to world), row-major" causality="output" variability="continuous" initial="calculated"> <!-- index 21 -->
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R[2,3]" valueReference="35" description="Attitude R (body to world), row-major" causality="output" variability="continuous" initial="calculated"> <!-- index 22 -->
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R[3,1]" valueReference="36" description="Attitude R (body to world), row-major" causality="output" variability="continuous" initial="calculated"> <!-- index 23 -->
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R[3,2]" valueReference="37" description="Attitude R (body to world), row-major" causality="output" variability="continuous" initial="calculated"> <!-- index 24 -->
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R[3,3]" valueReference="38" description="Attitude R (body to world), row-major" causality="output" variability="continuous" initial="calculated"> <!-- index 25 -->
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="omega[1]" valueReference="40" description="Body angular velocity" causality="output" variability="continuous" initial="calculated"> <!-- index 26 -->
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="omega[2]" valueReference="41" description="Body angular velocity" causality="output" variability="continuous" initial="calculated"> <!-- index 27 -->
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="omega[3]" valueReference="42" description="Body angular velocity" causality="output" variability="continuous" initial="calculated"> <!-- index 28 -->
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="energy" valueReference="43" description="Kinetic plus spring energy" causality="output" variability="continuous" initial="calculated"> <!-- index 29 -->
      <Real unit="J"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="17" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="18" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
