<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="camera" guid="{915941b6-3f77-ff98-9dbd-7aa83452668b}" description="Eye-in-hand pinhole camera at 120 Hz with r-frame latency and seeded pixel noise (physics.md §6.2)." generationTool="delta-cosim fmu-kit" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="camera" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="px"/>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="1"/>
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
    <ScalarVariable name="f" valueReference="0" description="Focal length (&gt; 0)" causality="parameter" variability="fixed" initial="exact"> <!-- index 1 -->
      <Real start="800.0" unit="px"/>
    </ScalarVariable>
    <ScalarVariable name="c_x" valueReference="1" description="Principal point, column" causality="parameter" variability="fixed" initial="exact"> <!-- index 2 -->
      <Real start="320.0" unit="px"/>
    </ScalarVariable>
    <ScalarVariable name="c_y" valueReference="2" description="Principal point, row" causality="parameter" variability="fixed" initial="exact"> <!-- index 3 -->
      <Real start="240.0" unit="px"/>
    </ScalarVariable>
    <ScalarVariable name="width" valueReference="3" description="Image width (&gt; 0)" causality="parameter" variability="fixed" initial="exact"> <!-- index 4 -->
      <Real start="640.0" unit="px"/>
    </ScalarVariable>
    <ScalarVariable name="height" valueReference="4" description="Image height (&gt; 0)" causality="parameter" variability="fixed" initial="exact"> <!-- index 5 -->
      <Real start="480.0" unit="px"/>
    </ScalarVariable>
    <ScalarVariable name="ball_radius" valueReference="5" description="Ball radius rho_b (&gt; 0)" causality="parameter" variability="fixed" initial="exact"> <!-- index 6 -->
      <Real start="0.02" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="offset[1]" valueReference="6" description="Lens centre from P, ^E p_C x" causality="parameter" variability="fixed" initial="exact"> <!-- index 7 -->
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="offset[2]" valueReference="7" description="Lens centre from P, ^E p_C y" causality="parameter" variability="fixed" initial="exact"> <!-- index 8 -->
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="offset[3]" valueReference="8" description="Lens centre from P, ^E p_C z" causality="parameter" variability="fixed" initial="exact"> <!-- index 9 -->
      <Real start="-0.05" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="latency" valueReference="9" description="Latency r in frames (&gt;= 1): frame k is released at t_{k+r}" causality="parameter" variability="fixed" initial="exact"> <!-- index 10 -->
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="noise" valueReference="10" description="Gaussian pixel noise on" causality="parameter" variability="fixed" initial="exact"> <!-- index 11 -->
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_uv" valueReference="11" description="Noise standard deviation of u and v (&gt;= 0)" causality="parameter" variability="fixed" initial="exact"> <!-- index 12 -->
      <Real start="0.1" unit="px"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_d" valueReference="12" description="Noise standard deviation of d (&gt;= 0)" causality="parameter" variability="fixed" initial="exact"> <!-- index 13 -->
      <Real start="0.2" unit="px"/>
    </ScalarVariable>
    <ScalarVariable name="seed" valueReference="13" description="Noise generator seed (same seed, same noise)" causality="parameter" variability="fixed" initial="exact"> <!-- index 14 -->
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="period" valueReference="26" description="Frame period T (&gt; 0); it samples on this clock whatever the communication step" causality="parameter" variability="fixed" initial="exact"> <!-- index 15 -->
      <Real start="0.008333333333333333" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="P[1]" valueReference="14" description="Platform position x" causality="input" variability="continuous"> <!-- index 16 -->
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="P[2]" valueReference="15" description="Platform position y" causality="input" variability="continuous"> <!-- index 17 -->
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="P[3]" valueReference="16" description="Platform position z" causality="input" variability="continuous"> <!-- index 18 -->
      <Real start="-0.75" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="p_ball[1]" valueReference="17" description="Ball position x" causality="input" variability="continuous"> <!-- index 19 -->
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="p_ball[2]" valueReference="18" description="Ball position y" causality="input" variability="continuous"> <!-- index 20 -->
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="p_ball[3]" valueReference="19" description="Ball position z" causality="input" variability="continuous"> <!-- index 21 -->
      <Real start="-1.15" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="u" valueReference="20" description="Column of the ball centre in the released frame" causality="output" variability="discrete" initial="calculated"> <!-- index 22 -->
      <Real unit="px"/>
    </ScalarVariable>
    <ScalarVariable name="v" valueReference="21" description="Row of the ball centre" causality="output" variability="discrete" initial="calculated"> <!-- index 23 -->
      <Real unit="px"/>
    </ScalarVariable>
    <ScalarVariable name="d" valueReference="22" description="Apparent ball diameter" causality="output" variability="discrete" initial="calculated"> <!-- index 24 -->
      <Real unit="px"/>
    </ScalarVariable>
    <ScalarVariable name="valid" valueReference="23" description="Ball in front of the lens and inside the image" causality="output" variability="discrete" initial="calculated"> <!-- index 25 -->
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="t_capture" valueReference="24" description="Capture time of the released frame" causality="output" variability="discrete" initial="calculated"> <!-- index 26 -->
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="frame" valueReference="25" description="Index of the released frame (-1 before the first)" causality="output" variability="discrete" initial="calculated"> <!-- index 27 -->
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="R_WC[1,1]" valueReference="27" description="Mounting ^W R_C (a rotation): diag(1, -1, -1) looks down (physics.md §6.2), [[0,0,1],[-1,0,0],[0,-1,0]] along +x_W (§9.1)" causality="parameter" variability="fixed" initial="exact"> <!-- index 28 -->
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_WC[1,2]" valueReference="28" description="Mounting ^W R_C (a rotation): diag(1, -1, -1) looks down (physics.md §6.2), [[0,0,1],[-1,0,0],[0,-1,0]] along +x_W (§9.1)" causality="parameter" variability="fixed" initial="exact"> <!-- index 29 -->
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_WC[1,3]" valueReference="29" description="Mounting ^W R_C (a rotation): diag(1, -1, -1) looks down (physics.md §6.2), [[0,0,1],[-1,0,0],[0,-1,0]] along +x_W (§9.1)" causality="parameter" variability="fixed" initial="exact"> <!-- index 30 -->
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_WC[2,1]" valueReference="30" description="Mounting ^W R_C (a rotation): diag(1, -1, -1) looks down (physics.md §6.2), [[0,0,1],[-1,0,0],[0,-1,0]] along +x_W (§9.1)" causality="parameter" variability="fixed" initial="exact"> <!-- index 31 -->
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_WC[2,2]" valueReference="31" description="Mounting ^W R_C (a rotation): diag(1, -1, -1) looks down (physics.md §6.2), [[0,0,1],[-1,0,0],[0,-1,0]] along +x_W (§9.1)" causality="parameter" variability="fixed" initial="exact"> <!-- index 32 -->
      <Real start="-1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_WC[2,3]" valueReference="32" description="Mounting ^W R_C (a rotation): diag(1, -1, -1) looks down (physics.md §6.2), [[0,0,1],[-1,0,0],[0,-1,0]] along +x_W (§9.1)" causality="parameter" variability="fixed" initial="exact"> <!-- index 33 -->
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_WC[3,1]" valueReference="33" description="Mounting ^W R_C (a rotation): diag(1, -1, -1) looks down (physics.md §6.2), [[0,0,1],[-1,0,0],[0,-1,0]] along +x_W (§9.1)" causality="parameter" variability="fixed" initial="exact"> <!-- index 34 -->
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_WC[3,2]" valueReference="34" description="Mounting ^W R_C (a rotation): diag(1, -1, -1) looks down (physics.md §6.2), [[0,0,1],[-1,0,0],[0,-1,0]] along +x_W (§9.1)" causality="parameter" variability="fixed" initial="exact"> <!-- index 35 -->
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R_WC[3,3]" valueReference="35" description="Mounting ^W R_C (a rotation): diag(1, -1, -1) looks down (physics.md §6.2), [[0,0,1],[-1,0,0],[0,-1,0]] along +x_W (§9.1)" causality="parameter" variability="fixed" initial="exact"> <!-- index 36 -->
      <Real start="-1.0" unit="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 28 29 30 31 32 33 34 35 36"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 28 29 30 31 32 33 34 35 36"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 28 29 30 31 32 33 34 35 36"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 28 29 30 31 32 33 34 35 36"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 28 29 30 31 32 33 34 35 36"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 28 29 30 31 32 33 34 35 36"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
