<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="trajectory_planner" guid="{cfbb8f6f-be7d-e94e-38bf-1ae256546ae1}" description="Sinusoidal-jerk trajectory planner with MVS/MAS/MJS saturation (physics.md §5)." generationTool="delta-cosim fmu-kit" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="trajectory_planner" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="m/s3"><BaseUnit m="1" s="-3"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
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
    <ScalarVariable name="v_max" valueReference="0" description="Velocity limit per axis MVS (&gt; 0)" causality="parameter" variability="fixed" initial="exact"> <!-- index 1 -->
      <Real start="4.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="a_lim" valueReference="1" description="Acceleration limit per axis MAS (&gt; 0)" causality="parameter" variability="fixed" initial="exact"> <!-- index 2 -->
      <Real start="20.0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="j_lim" valueReference="2" description="Jerk limit per axis MJS (&gt; 0)" causality="parameter" variability="fixed" initial="exact"> <!-- index 3 -->
      <Real start="8000.0" unit="m/s3"/>
    </ScalarVariable>
    <ScalarVariable name="isotropic" valueReference="3" description="Scale the three a_m by one factor (keeps the direction) instead of Fig. 8 per axis" causality="parameter" variability="fixed" initial="exact"> <!-- index 4 -->
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="period" valueReference="28" description="Planner period T (&gt; 0), the segment duration; it samples on this clock whatever the communication step" causality="parameter" variability="fixed" initial="exact"> <!-- index 5 -->
      <Real start="0.008333333333333333" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="p_f[1]" valueReference="4" description="Target x from the visual controller" causality="input" variability="continuous"> <!-- index 6 -->
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="p_f[2]" valueReference="5" description="Target y" causality="input" variability="continuous"> <!-- index 7 -->
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="p_f[3]" valueReference="6" description="Target z" causality="input" variability="continuous"> <!-- index 8 -->
      <Real start="-0.75" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="P_meas[1]" valueReference="7" description="Measured platform x (initial reference only)" causality="input" variability="continuous"> <!-- index 9 -->
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="P_meas[2]" valueReference="8" description="Measured platform y" causality="input" variability="continuous"> <!-- index 10 -->
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="P_meas[3]" valueReference="9" description="Measured platform z" causality="input" variability="continuous"> <!-- index 11 -->
      <Real start="-0.75" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="t0" valueReference="10" description="Start time of the segment started now" causality="output" variability="discrete" initial="calculated"> <!-- index 12 -->
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="duration" valueReference="11" description="Segment duration T" causality="output" variability="discrete" initial="calculated"> <!-- index 13 -->
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="p_i[1]" valueReference="12" description="Segment initial position x" causality="output" variability="discrete" initial="calculated"> <!-- index 14 -->
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="p_i[2]" valueReference="13" description="Segment initial position y" causality="output" variability="discrete" initial="calculated"> <!-- index 15 -->
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="p_i[3]" valueReference="14" description="Segment initial position z" causality="output" variability="discrete" initial="calculated"> <!-- index 16 -->
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v_i[1]" valueReference="15" description="Segment initial velocity x" causality="output" variability="discrete" initial="calculated"> <!-- index 17 -->
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_i[2]" valueReference="16" description="Segment initial velocity y" causality="output" variability="discrete" initial="calculated"> <!-- index 18 -->
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_i[3]" valueReference="17" description="Segment initial velocity z" causality="output" variability="discrete" initial="calculated"> <!-- index 19 -->
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="a_m[1]" valueReference="18" description="Segment peak acceleration x" causality="output" variability="discrete" initial="calculated"> <!-- index 20 -->
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="a_m[2]" valueReference="19" description="Segment peak acceleration y" causality="output" variability="discrete" initial="calculated"> <!-- index 21 -->
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="a_m[3]" valueReference="20" description="Segment peak acceleration z" causality="output" variability="discrete" initial="calculated"> <!-- index 22 -->
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="saturated" valueReference="21" description="Some axis was clamped: p_f is not reached this period" causality="output" variability="discrete" initial="calculated"> <!-- index 23 -->
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="p_ref[1]" valueReference="22" description="Reference position x now (previous segment)" causality="output" variability="discrete" initial="calculated"> <!-- index 24 -->
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="p_ref[2]" valueReference="23" description="Reference position y now" causality="output" variability="discrete" initial="calculated"> <!-- index 25 -->
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="p_ref[3]" valueReference="24" description="Reference position z now" causality="output" variability="discrete" initial="calculated"> <!-- index 26 -->
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v_ref[1]" valueReference="25" description="Reference velocity x now (previous segment)" causality="output" variability="discrete" initial="calculated"> <!-- index 27 -->
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_ref[2]" valueReference="26" description="Reference velocity y now" causality="output" variability="discrete" initial="calculated"> <!-- index 28 -->
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_ref[3]" valueReference="27" description="Reference velocity z now" causality="output" variability="discrete" initial="calculated"> <!-- index 29 -->
      <Real unit="m/s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="12" dependencies="6 7 8 9 10 11"/>
      <Unknown index="13" dependencies="6 7 8 9 10 11"/>
      <Unknown index="14" dependencies="6 7 8 9 10 11"/>
      <Unknown index="15" dependencies="6 7 8 9 10 11"/>
      <Unknown index="16" dependencies="6 7 8 9 10 11"/>
      <Unknown index="17" dependencies="6 7 8 9 10 11"/>
      <Unknown index="18" dependencies="6 7 8 9 10 11"/>
      <Unknown index="19" dependencies="6 7 8 9 10 11"/>
      <Unknown index="20" dependencies="6 7 8 9 10 11"/>
      <Unknown index="21" dependencies="6 7 8 9 10 11"/>
      <Unknown index="22" dependencies="6 7 8 9 10 11"/>
      <Unknown index="23" dependencies="6 7 8 9 10 11"/>
      <Unknown index="24" dependencies="9 10 11"/>
      <Unknown index="25" dependencies="9 10 11"/>
      <Unknown index="26" dependencies="9 10 11"/>
      <Unknown index="27" dependencies="9 10 11"/>
      <Unknown index="28" dependencies="9 10 11"/>
      <Unknown index="29" dependencies="9 10 11"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="12" dependencies="1 2 3 4 5 6 7 8 9 10 11"/>
      <Unknown index="13" dependencies="1 2 3 4 5 6 7 8 9 10 11"/>
      <Unknown index="14" dependencies="1 2 3 4 5 6 7 8 9 10 11"/>
      <Unknown index="15" dependencies="1 2 3 4 5 6 7 8 9 10 11"/>
      <Unknown index="16" dependencies="1 2 3 4 5 6 7 8 9 10 11"/>
      <Unknown index="17" dependencies="1 2 3 4 5 6 7 8 9 10 11"/>
      <Unknown index="18" dependencies="1 2 3 4 5 6 7 8 9 10 11"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6 7 8 9 10 11"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 8 9 10 11"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 10 11"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10 11"/>
      <Unknown index="24" dependencies="1 2 3 4 5 9 10 11"/>
      <Unknown index="25" dependencies="1 2 3 4 5 9 10 11"/>
      <Unknown index="26" dependencies="1 2 3 4 5 9 10 11"/>
      <Unknown index="27" dependencies="1 2 3 4 5 9 10 11"/>
      <Unknown index="28" dependencies="1 2 3 4 5 9 10 11"/>
      <Unknown index="29" dependencies="1 2 3 4 5 9 10 11"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
