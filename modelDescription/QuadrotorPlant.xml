<?xml version="1.0" encoding="UTF-8"?>
<!-- The one source of truth of the QuadrotorPlant interface. build.py generates the C
     value references, the variable table and the start values from this file,
     fills in guid (derived from this file's content) and SourceFiles, and
     checks ModelStructure against the causalities. Edit here, nowhere else. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="QuadrotorPlant"
  guid="@GUID@"
  description="Quadrotor altitude and attitude dynamics xddot = f(x, xdot) + g_o(x) Delta_g u + d(t) (Ton and MacKunis, CDC 2012, Eqs. (1)-(4), (10))"
  author="quadrotor-rise-fmu contributors"
  version="0.1.0"
  license="MIT"
  generationTool="build.py"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="QuadrotorPlant"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="false"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit rad="1" s="-1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit rad="1" s="-2"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: the call failed and names the variable or value at fault."/>
    <Category name="logStatusDiscard" description="Discards: the model left its domain of validity (SPEC Assumption 1)."/>
    <Category name="logStatusWarning" description="Warnings."/>
    <Category name="logCalls" description="Every FMI call with its arguments."/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="40.0" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="m" valueReference="0" causality="parameter" variability="fixed" initial="exact"
        description="True mass m (kg); must be > 0">
      <Real unit="kg" start="6.804"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="l" valueReference="1" causality="parameter" variability="fixed" initial="exact"
        description="True arm length l (m); must be > 0">
      <Real unit="m" start="0.6768"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="Jx" valueReference="2" causality="parameter" variability="fixed" initial="exact"
        description="True moment of inertia about the roll axis Jx (kg m2); must be > 0">
      <Real unit="kg.m2" start="0.6768"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="Jy" valueReference="3" causality="parameter" variability="fixed" initial="exact"
        description="True moment of inertia about the pitch axis Jy (kg m2); must be > 0">
      <Real unit="kg.m2" start="0.6768"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="Jz" valueReference="4" causality="parameter" variability="fixed" initial="exact"
        description="True moment of inertia about the yaw axis Jz (kg m2); must be > 0">
      <Real unit="kg.m2" start="0.011"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="g_grav" valueReference="5" causality="parameter" variability="fixed" initial="exact"
        description="Gravitational acceleration g (m/s2); must be > 0">
      <Real unit="m/s2" start="9.81"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="yaw_uses_l" valueReference="6" causality="parameter" variability="fixed" initial="exact"
        description="g_o[4,4] = l/Jz as the paper's Eq. (4) reads (true), or 1/Jz (false)">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="b[1]" valueReference="7" causality="parameter" variability="fixed" initial="exact"
        description="Input effectiveness b1 of the altitude z channel, Delta_g = diag(b1..b4), Eq. (10) (1); must be > 0">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="b[2]" valueReference="8" causality="parameter" variability="fixed" initial="exact"
        description="Input effectiveness b2 of the roll phi channel, Delta_g = diag(b1..b4), Eq. (10) (1); must be > 0">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="b[3]" valueReference="9" causality="parameter" variability="fixed" initial="exact"
        description="Input effectiveness b3 of the pitch theta channel, Delta_g = diag(b1..b4), Eq. (10) (1); must be > 0">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="b[4]" valueReference="10" causality="parameter" variability="fixed" initial="exact"
        description="Input effectiveness b4 of the yaw psi channel, Delta_g = diag(b1..b4), Eq. (10) (1); must be > 0">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="x0[1]" valueReference="11" causality="parameter" variability="fixed" initial="exact"
        description="Initial altitude z x1(0) (m)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="x0[2]" valueReference="12" causality="parameter" variability="fixed" initial="exact"
        description="Initial roll phi x2(0) (rad)">
      <Real unit="rad" displayUnit="deg" start="0.1"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="x0[3]" valueReference="13" causality="parameter" variability="fixed" initial="exact"
        description="Initial pitch theta x3(0) (rad)">
      <Real unit="rad" displayUnit="deg" start="0.1"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="x0[4]" valueReference="14" causality="parameter" variability="fixed" initial="exact"
        description="Initial yaw psi x4(0) (rad)">
      <Real unit="rad" displayUnit="deg" start="0.1"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="xdot0[1]" valueReference="15" causality="parameter" variability="fixed" initial="exact"
        description="Initial altitude z rate xdot1(0) (m/s)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="xdot0[2]" valueReference="16" causality="parameter" variability="fixed" initial="exact"
        description="Initial roll phi rate xdot2(0) (rad/s)">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="xdot0[3]" valueReference="17" causality="parameter" variability="fixed" initial="exact"
        description="Initial pitch theta rate xdot3(0) (rad/s)">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="xdot0[4]" valueReference="18" causality="parameter" variability="fixed" initial="exact"
        description="Initial yaw psi rate xdot4(0) (rad/s)">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="h_int" valueReference="19" causality="parameter" variability="fixed" initial="exact"
        description="Internal RK4 step (s); each doStep ends exactly on its communication point; must be > 0">
      <Real unit="s" start="0.001"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="sigma_d[1]" valueReference="20" causality="parameter" variability="fixed" initial="exact"
        description="Standard deviation of the Gaussian disturbance on the altitude z acceleration (m/s2); 0 = off; must be >= 0">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="sigma_d[2]" valueReference="21" causality="parameter" variability="fixed" initial="exact"
        description="Standard deviation of the Gaussian disturbance on the roll phi acceleration (rad/s2); 0 = off; must be >= 0">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="sigma_d[3]" valueReference="22" causality="parameter" variability="fixed" initial="exact"
        description="Standard deviation of the Gaussian disturbance on the pitch theta acceleration (rad/s2); 0 = off; must be >= 0">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="sigma_d[4]" valueReference="23" causality="parameter" variability="fixed" initial="exact"
        description="Standard deviation of the Gaussian disturbance on the yaw psi acceleration (rad/s2); 0 = off; must be >= 0">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="T_d" valueReference="24" causality="parameter" variability="fixed" initial="exact"
        description="Sample-and-hold period of the Gaussian disturbance (s); must be > 0">
      <Real unit="s" start="0.001"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="seed" valueReference="25" causality="parameter" variability="fixed" initial="exact"
        description="Seed of the Gaussian disturbance; the same seed gives the same bits on every machine">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="sin_amp[1,1]" valueReference="26" causality="parameter" variability="fixed" initial="exact"
        description="Amplitude of sinusoid 1 of the disturbance on the altitude z acceleration (m/s2); 0 = off">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="sin_amp[1,2]" valueReference="27" causality="parameter" variability="fixed" initial="exact"
        description="Amplitude of sinusoid 2 of the disturbance on the altitude z acceleration (m/s2); 0 = off">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="sin_amp[2,1]" valueReference="28" causality="parameter" variability="fixed" initial="exact"
        description="Amplitude of sinusoid 1 of the disturbance on the roll phi acceleration (rad/s2); 0 = off">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="sin_amp[2,2]" valueReference="29" causality="parameter" variability="fixed" initial="exact"
        description="Amplitude of sinusoid 2 of the disturbance on the roll phi acceleration (rad/s2); 0 = off">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="sin_amp[3,1]" valueReference="30" causality="parameter" variability="fixed" initial="exact"
        description="Amplitude of sinusoid 1 of the disturbance on the pitch theta acceleration (rad/s2); 0 = off">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="sin_amp[3,2]" valueReference="31" causality="parameter" variability="fixed" initial="exact"
        description="Amplitude of sinusoid 2 of the disturbance on the pitch theta acceleration (rad/s2); 0 = off">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="sin_amp[4,1]" valueReference="32" causality="parameter" variability="fixed" initial="exact"
        description="Amplitude of sinusoid 1 of the disturbance on the yaw psi acceleration (rad/s2); 0 = off">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="sin_amp[4,2]" valueReference="33" causality="parameter" variability="fixed" initial="exact"
        description="Amplitude of sinusoid 2 of the disturbance on the yaw psi acceleration (rad/s2); 0 = off">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="sin_freq[1,1]" valueReference="34" causality="parameter" variability="fixed" initial="exact"
        description="Frequency of sinusoid 1 of the disturbance on the altitude z acceleration (Hz); must be >= 0">
      <Real unit="Hz" start="0.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="sin_freq[1,2]" valueReference="35" causality="parameter" variability="fixed" initial="exact"
        description="Frequency of sinusoid 2 of the disturbance on the altitude z acceleration (Hz); must be >= 0">
      <Real unit="Hz" start="0.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="sin_freq[2,1]" valueReference="36" causality="parameter" variability="fixed" initial="exact"
        description="Frequency of sinusoid 1 of the disturbance on the roll phi acceleration (Hz); must be >= 0">
      <Real unit="Hz" start="0.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="sin_freq[2,2]" valueReference="37" causality="parameter" variability="fixed" initial="exact"
        description="Frequency of sinusoid 2 of the disturbance on the roll phi acceleration (Hz); must be >= 0">
      <Real unit="Hz" start="0.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="sin_freq[3,1]" valueReference="38" causality="parameter" variability="fixed" initial="exact"
        description="Frequency of sinusoid 1 of the disturbance on the pitch theta acceleration (Hz); must be >= 0">
      <Real unit="Hz" start="0.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="sin_freq[3,2]" valueReference="39" causality="parameter" variability="fixed" initial="exact"
        description="Frequency of sinusoid 2 of the disturbance on the pitch theta acceleration (Hz); must be >= 0">
      <Real unit="Hz" start="0.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="sin_freq[4,1]" valueReference="40" causality="parameter" variability="fixed" initial="exact"
        description="Frequency of sinusoid 1 of the disturbance on the yaw psi acceleration (Hz); must be >= 0">
      <Real unit="Hz" start="0.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="sin_freq[4,2]" valueReference="41" causality="parameter" variability="fixed" initial="exact"
        description="Frequency of sinusoid 2 of the disturbance on the yaw psi acceleration (Hz); must be >= 0">
      <Real unit="Hz" start="0.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="sin_phase[1,1]" valueReference="42" causality="parameter" variability="fixed" initial="exact"
        description="Phase of sinusoid 1 of the disturbance on the altitude z acceleration (rad)">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="sin_phase[1,2]" valueReference="43" causality="parameter" variability="fixed" initial="exact"
        description="Phase of sinusoid 2 of the disturbance on the altitude z acceleration (rad)">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="sin_phase[2,1]" valueReference="44" causality="parameter" variability="fixed" initial="exact"
        description="Phase of sinusoid 1 of the disturbance on the roll phi acceleration (rad)">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="sin_phase[2,2]" valueReference="45" causality="parameter" variability="fixed" initial="exact"
        description="Phase of sinusoid 2 of the disturbance on the roll phi acceleration (rad)">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="sin_phase[3,1]" valueReference="46" causality="parameter" variability="fixed" initial="exact"
        description="Phase of sinusoid 1 of the disturbance on the pitch theta acceleration (rad)">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="sin_phase[3,2]" valueReference="47" causality="parameter" variability="fixed" initial="exact"
        description="Phase of sinusoid 2 of the disturbance on the pitch theta acceleration (rad)">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="sin_phase[4,1]" valueReference="48" causality="parameter" variability="fixed" initial="exact"
        description="Phase of sinusoid 1 of the disturbance on the yaw psi acceleration (rad)">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="sin_phase[4,2]" valueReference="49" causality="parameter" variability="fixed" initial="exact"
        description="Phase of sinusoid 2 of the disturbance on the yaw psi acceleration (rad)">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="u[1]" valueReference="50" causality="input" variability="continuous"
        description="Input u1 of the altitude z channel (N), Eq. (1); the start value holds the default plant in hover">
      <Real unit="N" start="67.41918756365341"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="u[2]" valueReference="51" causality="input" variability="continuous"
        description="Input u2 of the roll phi channel (N), Eq. (1); the start value holds the default plant in hover">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="u[3]" valueReference="52" causality="input" variability="continuous"
        description="Input u3 of the pitch theta channel (N), Eq. (1); the start value holds the default plant in hover">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="u[4]" valueReference="53" causality="input" variability="continuous"
        description="Input u4 of the yaw psi channel (N), Eq. (1); the start value holds the default plant in hover">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="x[1]" valueReference="54" causality="output" variability="continuous" initial="calculated"
        description="Measured altitude z x1 (m)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="x[2]" valueReference="55" causality="output" variability="continuous" initial="calculated"
        description="Measured roll phi x2 (rad)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="x[3]" valueReference="56" causality="output" variability="continuous" initial="calculated"
        description="Measured pitch theta x3 (rad)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="x[4]" valueReference="57" causality="output" variability="continuous" initial="calculated"
        description="Measured yaw psi x4 (rad)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="xdot[1]" valueReference="58" causality="output" variability="continuous" initial="calculated"
        description="Measured altitude z rate xdot1 (m/s)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="xdot[2]" valueReference="59" causality="output" variability="continuous" initial="calculated"
        description="Measured roll phi rate xdot2 (rad/s)">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="xdot[3]" valueReference="60" causality="output" variability="continuous" initial="calculated"
        description="Measured pitch theta rate xdot3 (rad/s)">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="xdot[4]" valueReference="61" causality="output" variability="continuous" initial="calculated"
        description="Measured yaw psi rate xdot4 (rad/s)">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="xddot[1]" valueReference="62" causality="local" variability="continuous" initial="calculated"
        description="Acceleration xddot1 = f + g u + d of the altitude z channel (m/s2), Eq. (1)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="xddot[2]" valueReference="63" causality="local" variability="continuous" initial="calculated"
        description="Acceleration xddot2 = f + g u + d of the roll phi channel (rad/s2), Eq. (1)">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="xddot[3]" valueReference="64" causality="local" variability="continuous" initial="calculated"
        description="Acceleration xddot3 = f + g u + d of the pitch theta channel (rad/s2), Eq. (1)">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="xddot[4]" valueReference="65" causality="local" variability="continuous" initial="calculated"
        description="Acceleration xddot4 = f + g u + d of the yaw psi channel (rad/s2), Eq. (1)">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="d[1]" valueReference="66" causality="local" variability="continuous" initial="calculated"
        description="Disturbance d1 applied to the altitude z acceleration (m/s2)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="d[2]" valueReference="67" causality="local" variability="continuous" initial="calculated"
        description="Disturbance d2 applied to the roll phi acceleration (rad/s2)">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="d[3]" valueReference="68" causality="local" variability="continuous" initial="calculated"
        description="Disturbance d3 applied to the pitch theta acceleration (rad/s2)">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="d[4]" valueReference="69" causality="local" variability="continuous" initial="calculated"
        description="Disturbance d4 applied to the yaw psi acceleration (rad/s2)">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
