<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="LocoTrackWear" guid="{9d9fe647-a378-dcd4-d07e-471730948470}" description="Bo-Bo locomotive on flexible ballasted track with wheel/rail contact (FASTSIM) and online wheel wear" author="LocoTrackWear developers" version="0.1.0" copyright="Copyright 2026 LocoTrackWear developers" license="Apache-2.0" generationTool="locotrackwear 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="LocoTrackWear" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
      <DisplayUnit name="um" factor="1000000.0"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
      <DisplayUnit name="mm2" factor="1000000.0"/>
    </Unit>
    <Unit name="m4">
      <BaseUnit m="4"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
      <DisplayUnit name="t" factor="0.001"/>
    </Unit>
    <Unit name="kg/m">
      <BaseUnit kg="1" m="-1"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
      <DisplayUnit name="mrad" factor="1000.0"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="1/m">
      <BaseUnit m="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kN.m" factor="0.001"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
      <DisplayUnit name="MN/m" factor="1e-6"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
      <DisplayUnit name="kN.s/m" factor="0.001"/>
    </Unit>
    <Unit name="N.m2/rad">
      <BaseUnit kg="1" m="3" s="-2" rad="-1"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="MPa" factor="1e-6"/>
    </Unit>
    <Unit name="Pa/m">
      <BaseUnit kg="1" m="-2" s="-2"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
      <DisplayUnit name="kN.m/rad" factor="0.001"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Initialisation, steps, state save/restore and other events"/>
    <Category name="logStatusWarning" description="Messages with status fmi2Warning (always reported)"/>
    <Category name="logStatusError" description="Messages with status fmi2Error (always reported)"/>
    <Category name="logStatusFatal" description="Messages with status fmi2Fatal (always reported)"/>
    <Category name="logAll" description="All messages"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="65.754" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="vehicle.speed" valueReference="0" description="Constant forward speed V" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" min="0.1" max="100.0" start="16.666666666666668"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="vehicle.g" valueReference="1" description="Gravity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.1" max="100.0" start="9.81"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="vehicle.m_c" valueReference="2" description="Car body mass M_c" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1.0" max="1000000.0" start="61882.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="vehicle.m_t" valueReference="3" description="Bogie frame mass M_t" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1.0" max="100000.0" start="4698.5"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="vehicle.m_w" valueReference="4" description="Wheelset mass M_w" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1.0" max="100000.0" start="3562.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="vehicle.m_m" valueReference="5" description="Traction motor mass M_m" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1.0" max="100000.0" start="1100.5"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="vehicle.i_cx" valueReference="6" description="Car body roll inertia I_cx" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1.0" max="100000000.0" start="95970.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="vehicle.i_cy" valueReference="7" description="Car body pitch inertia I_cy" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1.0" max="100000000.0" start="1539900.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="vehicle.i_cz" valueReference="8" description="Car body yaw inertia I_cz" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1.0" max="100000000.0" start="1536740.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="vehicle.i_tx" valueReference="9" description="Bogie frame roll inertia I_tx" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1.0" max="10000000.0" start="2260.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="vehicle.i_ty" valueReference="10" description="Bogie frame pitch inertia I_ty" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1.0" max="10000000.0" start="8480.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="vehicle.i_tz" valueReference="11" description="Bogie frame yaw inertia I_tz" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1.0" max="10000000.0" start="10360.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="vehicle.i_wx" valueReference="12" description="Wheelset roll inertia I_wx" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1.0" max="10000000.0" start="2064.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="vehicle.i_wy" valueReference="13" description="Wheelset spin inertia I_wy (about the axle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1.0" max="10000000.0" start="573.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="vehicle.i_wz" valueReference="14" description="Wheelset yaw inertia I_wz" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1.0" max="10000000.0" start="2064.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="vehicle.i_mx" valueReference="15" description="Motor roll inertia I_mx" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1.0" max="10000000.0" start="320.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="vehicle.i_my" valueReference="16" description="Motor pitch inertia I_my" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1.0" max="10000000.0" start="350.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="vehicle.i_mz" valueReference="17" description="Motor yaw inertia I_mz" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1.0" max="10000000.0" start="320.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="vehicle.k_px" valueReference="18" description="Primary longitudinal stiffness per axle box K_px" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1.0" max="1000000000000.0" start="40830000.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="vehicle.k_py" valueReference="19" description="Primary lateral stiffness per axle box K_py" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1.0" max="1000000000000.0" start="4830000.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="vehicle.k_pz" valueReference="20" description="Primary vertical stiffness per axle box K_pz" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1.0" max="1000000000000.0" start="2910000.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="vehicle.k_sx" valueReference="21" description="Secondary longitudinal stiffness per bogie side K_sx" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1.0" max="1000000000000.0" start="697500.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="vehicle.k_sy" valueReference="22" description="Secondary lateral stiffness per bogie side K_sy" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1.0" max="1000000000000.0" start="697500.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="vehicle.k_sz" valueReference="23" description="Secondary vertical stiffness per bogie side K_sz" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1.0" max="1000000000000.0" start="1671000.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="vehicle.k_mz" valueReference="24" description="Motor nose suspension stiffness K_mz" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1.0" max="1000000000000.0" start="95000000.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="vehicle.k_tx" valueReference="25" description="Traction rod longitudinal stiffness K_tx" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1.0" max="1000000000000.0" start="50000000.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="vehicle.k_ty" valueReference="26" description="Traction rod lateral stiffness K_ty" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1.0" max="1000000000000.0" start="50000000.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="vehicle.l_c" valueReference="27" description="Half bogie pivot spacing l_c (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.5" max="20.0" start="4.5"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="vehicle.l_t" valueReference="28" description="Half bogie wheelbase l_t (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.5" max="5.0" start="1.4"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="vehicle.r0" valueReference="29" description="Nominal wheel rolling radius R0 (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.2" max="1.5" start="0.625"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="vehicle.b0" valueReference="30" description="Lateral semi-distance of the nominal rolling circles b0 (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.5" max="1.0" start="0.7465"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="vehicle.d_p" valueReference="31" description="Lateral semi-spacing of the primary springs (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.1" max="3.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="vehicle.d_pd" valueReference="32" description="Lateral semi-spacing of the primary vertical dampers (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.1" max="3.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="vehicle.d_s" valueReference="33" description="Lateral semi-spacing of the secondary springs (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.1" max="3.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="vehicle.d_sd" valueReference="34" description="Lateral semi-spacing of the secondary vertical dampers (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.1" max="3.0" start="1.1"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="vehicle.l_sld" valueReference="35" description="Longitudinal offset of the secondary lateral dampers from the bogie centre (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="5.0" start="1.8"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="vehicle.h_c" valueReference="36" description="Height of the car body CG above rail top (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.1" max="5.0" start="1.9"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="vehicle.h_s_top" valueReference="37" description="Height of the secondary spring top above rail top (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.1" max="5.0" start="1.2"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="vehicle.h_t" valueReference="38" description="Height of the bogie frame CG above rail top (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.1" max="5.0" start="0.8"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="vehicle.h_s_bottom" valueReference="39" description="Height of the secondary spring bottom above rail top (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.1" max="5.0" start="0.8"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="vehicle.h_p_top" valueReference="40" description="Height of the primary spring top above rail top (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.1" max="5.0" start="0.8"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="vehicle.h_tr" valueReference="41" description="Height of the traction rod above rail top (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="5.0" start="0.45"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="vehicle.l_m" valueReference="42" description="Motor CG longitudinal offset from its axle towards the bogie centre (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="3.0" start="0.45"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="vehicle.l_nose" valueReference="43" description="Motor nose link offset from the axle towards the bogie centre (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="3.0" start="0.9"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="vehicle.k_mb" valueReference="44" description="Motor suspension bearing vertical stiffness (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1.0" max="1000000000000.0" start="1000000000.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="vehicle.pd_c1" valueReference="45" description="Primary vertical damper: damping below the knee (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="20000.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="vehicle.pd_c2" valueReference="46" description="Primary vertical damper: damping above the knee (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="5000.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="vehicle.pd_v_knee" valueReference="47" description="Primary vertical damper: knee velocity (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" min="0.0001" max="10.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="vehicle.pd_k" valueReference="48" description="Primary vertical damper: joint stiffness (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1.0" max="1000000000000.0" start="10000000.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="vehicle.svd_c1" valueReference="49" description="Secondary vertical damper: damping below the knee (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="40000.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="vehicle.svd_c2" valueReference="50" description="Secondary vertical damper: damping above the knee (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="10000.0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="vehicle.svd_v_knee" valueReference="51" description="Secondary vertical damper: knee velocity (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" min="0.0001" max="10.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="vehicle.svd_k" valueReference="52" description="Secondary vertical damper: joint stiffness (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1.0" max="1000000000000.0" start="10000000.0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="vehicle.sld_c1" valueReference="53" description="Secondary lateral damper: damping below the knee (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="60000.0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="vehicle.sld_c2" valueReference="54" description="Secondary lateral damper: damping above the knee (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="15000.0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="vehicle.sld_v_knee" valueReference="55" description="Secondary lateral damper: knee velocity (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" min="0.0001" max="10.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="vehicle.sld_k" valueReference="56" description="Secondary lateral damper: joint stiffness (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1.0" max="1000000000000.0" start="10000000.0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="vehicle.bump_clearance" valueReference="57" description="Lateral bump stop clearance delta (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="0.5" start="0.02"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="vehicle.k_bump" valueReference="58" description="Lateral bump stop stiffness K_ST (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="1000000000000.0" start="2000000.0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="vehicle.k_db" valueReference="59" description="Drawbar stiffness k_db (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1.0" max="1000000000000.0" start="10000000.0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="vehicle.c_db" valueReference="60" description="Drawbar damping c_db (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000.0" start="200000.0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="track.flexible" valueReference="61" description="Flexible ballasted track (true) or rigid track (false)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="track.e_r" valueReference="62" description="Rail elastic modulus E_r" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="1000000000.0" max="1000000000000.0" start="205900000000.0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="track.nu_r" valueReference="63" description="Rail Poisson ratio (G = E / (2 (1 + nu)))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="0.499" start="0.3"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="track.rho_r" valueReference="64" description="Rail density rho_r" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="100.0" max="30000.0" start="7860.0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="track.i_r0" valueReference="65" description="Torsional (polar) inertia of the rail I_r0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m4" min="1e-9" max="0.01" start="3.741e-5"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="track.i_y" valueReference="66" description="Rail second moment of area about y (vertical bending) I_y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m4" min="1e-9" max="0.01" start="3.217e-5"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="track.i_z" valueReference="67" description="Rail second moment of area about z (lateral bending) I_z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m4" min="1e-9" max="0.01" start="5.24e-6"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="track.m_r" valueReference="68" description="Rail mass per unit length m_r" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m" min="1.0" max="1000.0" start="60.64"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="track.gk_r" valueReference="69" description="Rail torsional stiffness G_r K_r" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m2/rad" min="1.0" max="1000000000.0" start="195870.0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="track.kappa_ry" valueReference="70" description="Rail lateral bending shear coefficient kappa_ry" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.01" max="1.0" start="0.4057"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="track.kappa_rz" valueReference="71" description="Rail vertical bending shear coefficient kappa_rz" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.01" max="1.0" start="0.5329"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="track.h_torsion_centre" valueReference="72" description="Height of the rail torsion centre below the rail top (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="0.5" start="0.082"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="track.rail_height" valueReference="73" description="Rail height" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="0.5" start="0.176"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="track.foot_width" valueReference="74" description="Rail foot width b_f" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="0.5" start="0.15"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="track.m_s" valueReference="75" description="Sleeper mass (half) M_s" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1.0" max="10000.0" start="125.5"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="track.sleeper_length" valueReference="76" description="Sleeper length L_s (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.5" max="10.0" start="2.5"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="track.rail_seat" valueReference="77" description="Rail seat lateral position from the track centre (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.3" max="2.0" start="0.7525"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="track.k_pv" valueReference="78" description="Fastener vertical stiffness K_pv" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1.0" max="1000000000000.0" start="65000000.0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="track.k_ph" valueReference="79" description="Fastener lateral stiffness K_ph" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1.0" max="1000000000000.0" start="20000000.0"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="track.c_pv" valueReference="80" description="Fastener vertical damping C_pv" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000.0" start="75000.0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="track.c_ph" valueReference="81" description="Fastener lateral damping C_ph" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000.0" start="50000.0"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="track.l_s" valueReference="82" description="Sleeper spacing l_s" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.1" max="2.0" start="0.545"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="track.l_e" valueReference="83" description="Effective support length of half sleeper l_e" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.1" max="5.0" start="0.95"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="track.l_b" valueReference="84" description="Sleeper width l_b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.05" max="2.0" start="0.273"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="track.rho_b" valueReference="85" description="Ballast density rho_b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="100.0" max="10000.0" start="1800.0"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="track.e_b" valueReference="86" description="Ballast elastic modulus E_b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="100000.0" max="100000000000.0" start="110000000.0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="track.c_b" valueReference="87" description="Ballast damping C_b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000.0" start="58800.0"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="track.k_w" valueReference="88" description="Ballast shear stiffness K_w" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="1000000000000.0" start="78400000.0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="track.c_w" valueReference="89" description="Ballast shear damping C_w" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000.0" start="80000.0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="track.alpha" valueReference="90" description="Ballast stress distribution angle alpha" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.01" max="1.5" start="0.6108652381980153"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="track.h_b" valueReference="91" description="Ballast thickness h_b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="3.0" start="0.45"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="track.e_f" valueReference="92" description="Subgrade K30 modulus E_f" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa/m" min="100000.0" max="100000000000.0" start="90000000.0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="track.c_f" valueReference="93" description="Subgrade damping C_f" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000.0" start="31150.0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="track.k_bh" valueReference="94" description="Lateral ballast resistance stiffness K_bh (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1.0" max="1000000000000.0" start="50000000.0"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="track.c_bh" valueReference="95" description="Lateral ballast resistance damping C_bh (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000.0" start="40000.0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="track.rail_inclination" valueReference="96" description="Rail inclination towards the track centre (0.025 = 1:40)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="0.1" start="0.025"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="track.gauge" valueReference="97" description="Track gauge" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.6" max="2.0" start="1.435"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="track.window.length" valueReference="98" description="Tracking window length l_r" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="5.0" max="500.0" start="40.0"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="track.modes.lateral" valueReference="99" description="Number of lateral rail bending modes N_L" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="60"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="track.modes.vertical" valueReference="100" description="Number of vertical rail bending modes N_V" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="80"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="track.modes.torsion" valueReference="101" description="Number of rail torsion modes N_T" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="60"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="track.curve.radius" valueReference="102" description="Curve radius R (0 = straight track; otherwise &gt;= 50 m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1000000.0" start="300.0"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="track.curve.superelevation" valueReference="103" description="Superelevation h of the circular arc (cant angle asin(h / 1.5 m))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="0.3" start="0.142"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="track.curve.direction" valueReference="104" description="+1: left rail is the outer rail (curve to the right), -1: right rail outer (0 is rejected)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="-1" max="1" start="1"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="track.layout.tangent_in" valueReference="105" description="Length of the entry tangent" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="100000.0" start="50.0"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="track.layout.transition_in" valueReference="106" description="Length of the entry transition (clothoid)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="100000.0" start="80.0"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="track.layout.circular" valueReference="107" description="Length of the circular arc" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="100000.0" start="800.0"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="track.layout.transition_out" valueReference="108" description="Length of the exit transition (clothoid)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="100000.0" start="80.0"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="track.layout.tangent_out" valueReference="109" description="Length of the exit tangent" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="100000.0" start="80.0"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="track.layout.table" valueReference="110" description="Optional layout table (distance, curvature, cant) in resources/; empty = use the parameters" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="track.irregularity.enabled" valueReference="111" description="Random track irregularities on/off" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="track.irregularity.spectrum" valueReference="112" description="Irregularity spectrum: 1 Chinese mainline, 2 US FRA" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="track.irregularity.fra_class" valueReference="113" description="FRA track class 1..6 (spectrum 2)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="6" start="6"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="track.irregularity.seed" valueReference="114" description="Seed of the random phases" causality="parameter" variability="fixed" initial="exact">
      <Integer min="-2147483648" max="2147483647" start="1"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="track.irregularity.scale" valueReference="115" description="Amplitude scale factor" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="100.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="track.irregularity.wavelength_min" valueReference="116" description="Shortest irregularity wavelength" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.1" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="track.irregularity.wavelength_max" valueReference="117" description="Longest irregularity wavelength" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.1" max="1000.0" start="120.0"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="contact.friction" valueReference="118" description="Wheel-rail friction coefficient (tunable)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0.0" max="1.5" start="0.3"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="contact.wheel_profile" valueReference="119" description="Wheel profile file name in resources/" causality="parameter" variability="fixed" initial="exact">
      <String start="S1002_wheel.csv"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="contact.rail_profile" valueReference="120" description="Rail profile file name in resources/" causality="parameter" variability="fixed" initial="exact">
      <String start="UIC60_rail.csv"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="contact.flange_back_spacing" valueReference="121" description="Flange-back spacing of the wheelset" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1.0" max="2.0" start="1.36"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="contact.gauge_depth" valueReference="122" description="Depth below the rail top at which the gauge is measured" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="0.05" start="0.014"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="contact.e" valueReference="123" description="Young&apos;s modulus of wheel and rail steel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="1000000000.0" max="1000000000000.0" start="210000000000.0"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="contact.nu" valueReference="124" description="Poisson ratio of wheel and rail steel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="0.499" start="0.28"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="contact.g_shear" valueReference="125" description="Shear modulus of wheel and rail steel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="1000000000.0" max="1000000000000.0" start="82000000000.0"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="contact.normal_damping" valueReference="126" description="Viscous damping of the normal contact per wheel, shared by its contacts by load (assumed; 0 = undamped Hertz)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="100000.0"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="contact.hertz_conical" valueReference="127" description="Hertz constant: false = worn-shaped tread (3.86 R^-0.115), true = conical (4.57 R^-0.149)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="contact.fastsim.nx" valueReference="128" description="FASTSIM cells along the rolling direction" causality="parameter" variability="fixed" initial="exact">
      <Integer min="2" max="200" start="50"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="contact.fastsim.ny" valueReference="129" description="FASTSIM strips across the rolling direction" causality="parameter" variability="fixed" initial="exact">
      <Integer min="2" max="200" start="16"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="wear.enabled" valueReference="130" description="Online wheel wear on/off" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="wear.update_strategy" valueReference="131" description="Profile update strategy: 0 fixed profiles, 1 update once per wheel revolution" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="wear.density" valueReference="132" description="Wheel steel density" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="1000.0" max="20000.0" start="7800.0"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="wear.filter_window" valueReference="133" description="Moving-average filter window of the wear distribution" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="0.05" start="0.002"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="wear.mileage_factor" valueReference="134" description="Wear multiplication factor (tunable)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0.0" max="10000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="wear.fine_grid" valueReference="135" description="Spacing of the fine wear accumulation grid" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="0.001" start="0.0001"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="solver.step" valueReference="136" description="Internal integration step h; 0 (default) = chosen by the model: 5e-4 s on rigid track with the Kik-Piotrowski zones (contact.normal_law 2; 4e-4 s with the explicit coupling), 2e-4 s on flexible track (implicit coupling, rail modes no denser than the defaults) with either kind of zones (normal_law 2 or 3), else 1e-4 s (the largest steps within the accuracy table&apos;s tolerances); 1e-7 at least otherwise; above 1e-4 s the flexible track&apos;s large-step variant (fastener forcing held over the step, 50 Hz rail-velocity low-pass)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="0.01" start="0.0"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="solver.psi" valueReference="137" description="Zhai&apos;s integration parameter psi" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="solver.phi" valueReference="138" description="Zhai&apos;s integration parameter phi" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="traction.torque[1]" valueReference="139" description="Axle torque on wheelset 1 (positive = traction)" causality="input" variability="continuous">
      <Real unit="N.m" displayUnit="kN.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="traction.torque[2]" valueReference="140" description="Axle torque on wheelset 2 (positive = traction)" causality="input" variability="continuous">
      <Real unit="N.m" displayUnit="kN.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="traction.torque[3]" valueReference="141" description="Axle torque on wheelset 3 (positive = traction)" causality="input" variability="continuous">
      <Real unit="N.m" displayUnit="kN.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="traction.torque[4]" valueReference="142" description="Axle torque on wheelset 4 (positive = traction)" causality="input" variability="continuous">
      <Real unit="N.m" displayUnit="kN.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="vehicle.position" valueReference="143" description="Distance of the car body centre along the track" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="carbody.floor[1].acc_y" valueReference="144" description="Car body floor lateral acceleration above bogie 1 (track frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="carbody.floor[1].acc_z" valueReference="145" description="Car body floor vertical acceleration above bogie 1 (track frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="carbody.floor[2].acc_y" valueReference="146" description="Car body floor lateral acceleration above bogie 2 (track frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="carbody.floor[2].acc_z" valueReference="147" description="Car body floor vertical acceleration above bogie 2 (track frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="wheelset[1].y" valueReference="148" description="Wheelset lateral displacement relative to the track centre line (+ left)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="wheelset[1].yaw" valueReference="149" description="Wheelset yaw angle relative to the track (+ nose left)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="mrad"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="wheelset[1].angular_velocity" valueReference="150" description="Wheelset spin speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="wheelset[1].unloading_ratio" valueReference="151" description="Max over both wheels of (P_static - P)/P_static, 0 if none" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="wheelset[1].gauge_widening" valueReference="152" description="Dynamic gauge widening under the wheelset (0 on rigid track)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="wheelset[1].left.P" valueReference="153" description="Vertical wheel-rail force (wheel on rail, track z, + down on the rail)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="wheelset[1].left.Q" valueReference="154" description="Lateral wheel-rail force (wheel on rail, + towards the field side)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="wheelset[1].left.derailment_coefficient" valueReference="155" description="Derailment coefficient Q/P" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="wheelset[1].left.creep_force_long" valueReference="156" description="Total longitudinal creep force on the wheel (contact axes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="wheelset[1].left.creep_force_lat" valueReference="157" description="Total lateral creep force on the wheel (contact axes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="wheelset[1].left.creepage_long" valueReference="158" description="Longitudinal creepage of the main contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="wheelset[1].left.creepage_lat" valueReference="159" description="Lateral creepage of the main contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="wheelset[1].left.spin" valueReference="160" description="Spin creepage of the main contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="wheelset[1].left.contact_count" valueReference="161" description="Number of contact points of the wheel" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="wheelset[1].left.normal_force" valueReference="162" description="Normal force of the main contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="wheelset[1].left.contact_a" valueReference="163" description="Main contact: semi-axis along the rolling direction" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="wheelset[1].left.contact_b" valueReference="164" description="Main contact: lateral semi-axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="wheelset[1].left.contact_angle" valueReference="165" description="Main contact: contact angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="wheelset[1].left.contact_position" valueReference="166" description="Main contact: wheel profile coordinate s_w (+ towards the flange)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="wheelset[1].left.rail_y" valueReference="167" description="Rail lateral displacement at the contact, total = rail_elastic_y + irregularity_y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="wheelset[1].left.rail_z" valueReference="168" description="Rail vertical displacement at the contact, total = rail_elastic_z + irregularity_z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="wheelset[1].left.rail_roll" valueReference="169" description="Rail roll at the contact (elastic only: the irregularities do not roll the rail; = rail_elastic_roll)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="mrad"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="wheelset[1].left.wear_number" valueReference="170" description="Wear number T gamma summed over the wheel&apos;s contacts" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="wheelset[1].left.wear_area" valueReference="171" description="Accumulated wear area of the wheel profile" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="wheelset[1].left.wear_depth_max" valueReference="172" description="Maximum accumulated wear depth" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[1]" valueReference="173" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[2]" valueReference="174" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[3]" valueReference="175" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[4]" valueReference="176" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[5]" valueReference="177" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[6]" valueReference="178" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[7]" valueReference="179" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[8]" valueReference="180" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[9]" valueReference="181" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[10]" valueReference="182" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[11]" valueReference="183" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[12]" valueReference="184" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[13]" valueReference="185" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[14]" valueReference="186" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[15]" valueReference="187" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[16]" valueReference="188" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[17]" valueReference="189" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[18]" valueReference="190" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[19]" valueReference="191" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[20]" valueReference="192" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[21]" valueReference="193" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[22]" valueReference="194" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[23]" valueReference="195" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[24]" valueReference="196" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[25]" valueReference="197" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[26]" valueReference="198" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[27]" valueReference="199" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[28]" valueReference="200" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[29]" valueReference="201" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[30]" valueReference="202" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[31]" valueReference="203" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[32]" valueReference="204" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[33]" valueReference="205" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[34]" valueReference="206" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[35]" valueReference="207" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[36]" valueReference="208" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[37]" valueReference="209" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[38]" valueReference="210" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[39]" valueReference="211" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[40]" valueReference="212" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[41]" valueReference="213" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[42]" valueReference="214" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[43]" valueReference="215" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[44]" valueReference="216" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[45]" valueReference="217" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[46]" valueReference="218" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[47]" valueReference="219" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[48]" valueReference="220" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[49]" valueReference="221" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[50]" valueReference="222" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[51]" valueReference="223" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[52]" valueReference="224" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[53]" valueReference="225" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[54]" valueReference="226" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[55]" valueReference="227" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[56]" valueReference="228" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[57]" valueReference="229" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[58]" valueReference="230" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[59]" valueReference="231" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[60]" valueReference="232" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[61]" valueReference="233" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[62]" valueReference="234" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 236 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[63]" valueReference="235" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 237 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[64]" valueReference="236" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 238 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[65]" valueReference="237" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 239 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[66]" valueReference="238" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 240 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[67]" valueReference="239" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 241 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[68]" valueReference="240" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 242 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[69]" valueReference="241" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 243 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[70]" valueReference="242" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 244 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[71]" valueReference="243" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 245 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[72]" valueReference="244" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 246 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[73]" valueReference="245" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 247 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[74]" valueReference="246" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 248 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[75]" valueReference="247" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 249 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[76]" valueReference="248" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 250 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[77]" valueReference="249" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 251 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[78]" valueReference="250" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 252 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[79]" valueReference="251" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 253 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[80]" valueReference="252" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 254 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[81]" valueReference="253" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 255 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[82]" valueReference="254" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 256 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[83]" valueReference="255" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 257 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[84]" valueReference="256" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 258 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[85]" valueReference="257" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 259 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[86]" valueReference="258" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 260 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[87]" valueReference="259" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 261 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[88]" valueReference="260" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 262 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[89]" valueReference="261" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 263 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[90]" valueReference="262" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 264 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[91]" valueReference="263" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 265 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[92]" valueReference="264" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 266 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[93]" valueReference="265" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 267 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[94]" valueReference="266" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 268 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[95]" valueReference="267" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 269 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[96]" valueReference="268" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 270 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[97]" valueReference="269" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 271 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[98]" valueReference="270" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 272 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[99]" valueReference="271" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 273 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[100]" valueReference="272" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 274 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[101]" valueReference="273" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 275 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[102]" valueReference="274" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 276 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[103]" valueReference="275" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 277 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[104]" valueReference="276" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 278 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[105]" valueReference="277" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 279 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[106]" valueReference="278" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 280 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[107]" valueReference="279" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 281 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[108]" valueReference="280" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 282 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[109]" valueReference="281" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 283 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[110]" valueReference="282" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 284 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[111]" valueReference="283" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 285 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[112]" valueReference="284" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 286 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[113]" valueReference="285" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 287 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[114]" valueReference="286" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 288 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[115]" valueReference="287" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 289 -->
    <ScalarVariable name="wheelset[1].left.wear_depth[116]" valueReference="288" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 290 -->
    <ScalarVariable name="wheelset[1].right.P" valueReference="289" description="Vertical wheel-rail force (wheel on rail, track z, + down on the rail)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 291 -->
    <ScalarVariable name="wheelset[1].right.Q" valueReference="290" description="Lateral wheel-rail force (wheel on rail, + towards the field side)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 292 -->
    <ScalarVariable name="wheelset[1].right.derailment_coefficient" valueReference="291" description="Derailment coefficient Q/P" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 293 -->
    <ScalarVariable name="wheelset[1].right.creep_force_long" valueReference="292" description="Total longitudinal creep force on the wheel (contact axes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 294 -->
    <ScalarVariable name="wheelset[1].right.creep_force_lat" valueReference="293" description="Total lateral creep force on the wheel (contact axes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 295 -->
    <ScalarVariable name="wheelset[1].right.creepage_long" valueReference="294" description="Longitudinal creepage of the main contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 296 -->
    <ScalarVariable name="wheelset[1].right.creepage_lat" valueReference="295" description="Lateral creepage of the main contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 297 -->
    <ScalarVariable name="wheelset[1].right.spin" valueReference="296" description="Spin creepage of the main contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <!-- index 298 -->
    <ScalarVariable name="wheelset[1].right.contact_count" valueReference="297" description="Number of contact points of the wheel" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 299 -->
    <ScalarVariable name="wheelset[1].right.normal_force" valueReference="298" description="Normal force of the main contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 300 -->
    <ScalarVariable name="wheelset[1].right.contact_a" valueReference="299" description="Main contact: semi-axis along the rolling direction" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 301 -->
    <ScalarVariable name="wheelset[1].right.contact_b" valueReference="300" description="Main contact: lateral semi-axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 302 -->
    <ScalarVariable name="wheelset[1].right.contact_angle" valueReference="301" description="Main contact: contact angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 303 -->
    <ScalarVariable name="wheelset[1].right.contact_position" valueReference="302" description="Main contact: wheel profile coordinate s_w (+ towards the flange)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 304 -->
    <ScalarVariable name="wheelset[1].right.rail_y" valueReference="303" description="Rail lateral displacement at the contact, total = rail_elastic_y + irregularity_y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 305 -->
    <ScalarVariable name="wheelset[1].right.rail_z" valueReference="304" description="Rail vertical displacement at the contact, total = rail_elastic_z + irregularity_z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 306 -->
    <ScalarVariable name="wheelset[1].right.rail_roll" valueReference="305" description="Rail roll at the contact (elastic only: the irregularities do not roll the rail; = rail_elastic_roll)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="mrad"/>
    </ScalarVariable>
    <!-- index 307 -->
    <ScalarVariable name="wheelset[1].right.wear_number" valueReference="306" description="Wear number T gamma summed over the wheel&apos;s contacts" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 308 -->
    <ScalarVariable name="wheelset[1].right.wear_area" valueReference="307" description="Accumulated wear area of the wheel profile" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- index 309 -->
    <ScalarVariable name="wheelset[1].right.wear_depth_max" valueReference="308" description="Maximum accumulated wear depth" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 310 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[1]" valueReference="309" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 311 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[2]" valueReference="310" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 312 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[3]" valueReference="311" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 313 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[4]" valueReference="312" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 314 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[5]" valueReference="313" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 315 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[6]" valueReference="314" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 316 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[7]" valueReference="315" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 317 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[8]" valueReference="316" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 318 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[9]" valueReference="317" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 319 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[10]" valueReference="318" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 320 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[11]" valueReference="319" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 321 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[12]" valueReference="320" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 322 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[13]" valueReference="321" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 323 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[14]" valueReference="322" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 324 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[15]" valueReference="323" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 325 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[16]" valueReference="324" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 326 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[17]" valueReference="325" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 327 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[18]" valueReference="326" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 328 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[19]" valueReference="327" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 329 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[20]" valueReference="328" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 330 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[21]" valueReference="329" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 331 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[22]" valueReference="330" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 332 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[23]" valueReference="331" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 333 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[24]" valueReference="332" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 334 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[25]" valueReference="333" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 335 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[26]" valueReference="334" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 336 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[27]" valueReference="335" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 337 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[28]" valueReference="336" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 338 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[29]" valueReference="337" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 339 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[30]" valueReference="338" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 340 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[31]" valueReference="339" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 341 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[32]" valueReference="340" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 342 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[33]" valueReference="341" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 343 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[34]" valueReference="342" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 344 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[35]" valueReference="343" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 345 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[36]" valueReference="344" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 346 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[37]" valueReference="345" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 347 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[38]" valueReference="346" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 348 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[39]" valueReference="347" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 349 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[40]" valueReference="348" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 350 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[41]" valueReference="349" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 351 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[42]" valueReference="350" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 352 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[43]" valueReference="351" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 353 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[44]" valueReference="352" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 354 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[45]" valueReference="353" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 355 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[46]" valueReference="354" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 356 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[47]" valueReference="355" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 357 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[48]" valueReference="356" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 358 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[49]" valueReference="357" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 359 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[50]" valueReference="358" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 360 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[51]" valueReference="359" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 361 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[52]" valueReference="360" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 362 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[53]" valueReference="361" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 363 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[54]" valueReference="362" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 364 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[55]" valueReference="363" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 365 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[56]" valueReference="364" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 366 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[57]" valueReference="365" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 367 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[58]" valueReference="366" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 368 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[59]" valueReference="367" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 369 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[60]" valueReference="368" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 370 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[61]" valueReference="369" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 371 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[62]" valueReference="370" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 372 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[63]" valueReference="371" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 373 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[64]" valueReference="372" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 374 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[65]" valueReference="373" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 375 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[66]" valueReference="374" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 376 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[67]" valueReference="375" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 377 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[68]" valueReference="376" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 378 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[69]" valueReference="377" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 379 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[70]" valueReference="378" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 380 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[71]" valueReference="379" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 381 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[72]" valueReference="380" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 382 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[73]" valueReference="381" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 383 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[74]" valueReference="382" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 384 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[75]" valueReference="383" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 385 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[76]" valueReference="384" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 386 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[77]" valueReference="385" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 387 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[78]" valueReference="386" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 388 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[79]" valueReference="387" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 389 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[80]" valueReference="388" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 390 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[81]" valueReference="389" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 391 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[82]" valueReference="390" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 392 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[83]" valueReference="391" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 393 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[84]" valueReference="392" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 394 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[85]" valueReference="393" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 395 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[86]" valueReference="394" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 396 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[87]" valueReference="395" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 397 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[88]" valueReference="396" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 398 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[89]" valueReference="397" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 399 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[90]" valueReference="398" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 400 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[91]" valueReference="399" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 401 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[92]" valueReference="400" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 402 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[93]" valueReference="401" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 403 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[94]" valueReference="402" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 404 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[95]" valueReference="403" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 405 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[96]" valueReference="404" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 406 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[97]" valueReference="405" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 407 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[98]" valueReference="406" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 408 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[99]" valueReference="407" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 409 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[100]" valueReference="408" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 410 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[101]" valueReference="409" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 411 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[102]" valueReference="410" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 412 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[103]" valueReference="411" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 413 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[104]" valueReference="412" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 414 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[105]" valueReference="413" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 415 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[106]" valueReference="414" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 416 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[107]" valueReference="415" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 417 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[108]" valueReference="416" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 418 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[109]" valueReference="417" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 419 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[110]" valueReference="418" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 420 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[111]" valueReference="419" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 421 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[112]" valueReference="420" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 422 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[113]" valueReference="421" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 423 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[114]" valueReference="422" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 424 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[115]" valueReference="423" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 425 -->
    <ScalarVariable name="wheelset[1].right.wear_depth[116]" valueReference="424" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 426 -->
    <ScalarVariable name="wheelset[2].y" valueReference="425" description="Wheelset lateral displacement relative to the track centre line (+ left)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 427 -->
    <ScalarVariable name="wheelset[2].yaw" valueReference="426" description="Wheelset yaw angle relative to the track (+ nose left)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="mrad"/>
    </ScalarVariable>
    <!-- index 428 -->
    <ScalarVariable name="wheelset[2].angular_velocity" valueReference="427" description="Wheelset spin speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 429 -->
    <ScalarVariable name="wheelset[2].unloading_ratio" valueReference="428" description="Max over both wheels of (P_static - P)/P_static, 0 if none" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 430 -->
    <ScalarVariable name="wheelset[2].gauge_widening" valueReference="429" description="Dynamic gauge widening under the wheelset (0 on rigid track)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 431 -->
    <ScalarVariable name="wheelset[2].left.P" valueReference="430" description="Vertical wheel-rail force (wheel on rail, track z, + down on the rail)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 432 -->
    <ScalarVariable name="wheelset[2].left.Q" valueReference="431" description="Lateral wheel-rail force (wheel on rail, + towards the field side)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 433 -->
    <ScalarVariable name="wheelset[2].left.derailment_coefficient" valueReference="432" description="Derailment coefficient Q/P" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 434 -->
    <ScalarVariable name="wheelset[2].left.creep_force_long" valueReference="433" description="Total longitudinal creep force on the wheel (contact axes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 435 -->
    <ScalarVariable name="wheelset[2].left.creep_force_lat" valueReference="434" description="Total lateral creep force on the wheel (contact axes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 436 -->
    <ScalarVariable name="wheelset[2].left.creepage_long" valueReference="435" description="Longitudinal creepage of the main contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 437 -->
    <ScalarVariable name="wheelset[2].left.creepage_lat" valueReference="436" description="Lateral creepage of the main contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 438 -->
    <ScalarVariable name="wheelset[2].left.spin" valueReference="437" description="Spin creepage of the main contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <!-- index 439 -->
    <ScalarVariable name="wheelset[2].left.contact_count" valueReference="438" description="Number of contact points of the wheel" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 440 -->
    <ScalarVariable name="wheelset[2].left.normal_force" valueReference="439" description="Normal force of the main contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 441 -->
    <ScalarVariable name="wheelset[2].left.contact_a" valueReference="440" description="Main contact: semi-axis along the rolling direction" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 442 -->
    <ScalarVariable name="wheelset[2].left.contact_b" valueReference="441" description="Main contact: lateral semi-axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 443 -->
    <ScalarVariable name="wheelset[2].left.contact_angle" valueReference="442" description="Main contact: contact angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 444 -->
    <ScalarVariable name="wheelset[2].left.contact_position" valueReference="443" description="Main contact: wheel profile coordinate s_w (+ towards the flange)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 445 -->
    <ScalarVariable name="wheelset[2].left.rail_y" valueReference="444" description="Rail lateral displacement at the contact, total = rail_elastic_y + irregularity_y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 446 -->
    <ScalarVariable name="wheelset[2].left.rail_z" valueReference="445" description="Rail vertical displacement at the contact, total = rail_elastic_z + irregularity_z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 447 -->
    <ScalarVariable name="wheelset[2].left.rail_roll" valueReference="446" description="Rail roll at the contact (elastic only: the irregularities do not roll the rail; = rail_elastic_roll)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="mrad"/>
    </ScalarVariable>
    <!-- index 448 -->
    <ScalarVariable name="wheelset[2].left.wear_number" valueReference="447" description="Wear number T gamma summed over the wheel&apos;s contacts" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 449 -->
    <ScalarVariable name="wheelset[2].left.wear_area" valueReference="448" description="Accumulated wear area of the wheel profile" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- index 450 -->
    <ScalarVariable name="wheelset[2].left.wear_depth_max" valueReference="449" description="Maximum accumulated wear depth" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 451 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[1]" valueReference="450" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 452 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[2]" valueReference="451" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 453 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[3]" valueReference="452" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 454 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[4]" valueReference="453" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 455 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[5]" valueReference="454" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 456 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[6]" valueReference="455" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 457 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[7]" valueReference="456" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 458 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[8]" valueReference="457" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 459 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[9]" valueReference="458" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 460 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[10]" valueReference="459" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 461 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[11]" valueReference="460" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 462 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[12]" valueReference="461" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 463 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[13]" valueReference="462" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 464 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[14]" valueReference="463" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 465 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[15]" valueReference="464" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 466 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[16]" valueReference="465" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 467 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[17]" valueReference="466" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 468 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[18]" valueReference="467" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 469 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[19]" valueReference="468" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 470 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[20]" valueReference="469" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 471 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[21]" valueReference="470" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 472 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[22]" valueReference="471" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 473 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[23]" valueReference="472" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 474 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[24]" valueReference="473" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 475 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[25]" valueReference="474" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 476 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[26]" valueReference="475" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 477 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[27]" valueReference="476" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 478 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[28]" valueReference="477" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 479 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[29]" valueReference="478" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 480 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[30]" valueReference="479" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 481 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[31]" valueReference="480" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 482 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[32]" valueReference="481" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 483 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[33]" valueReference="482" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 484 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[34]" valueReference="483" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 485 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[35]" valueReference="484" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 486 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[36]" valueReference="485" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 487 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[37]" valueReference="486" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 488 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[38]" valueReference="487" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 489 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[39]" valueReference="488" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 490 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[40]" valueReference="489" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 491 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[41]" valueReference="490" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 492 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[42]" valueReference="491" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 493 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[43]" valueReference="492" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 494 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[44]" valueReference="493" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 495 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[45]" valueReference="494" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 496 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[46]" valueReference="495" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 497 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[47]" valueReference="496" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 498 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[48]" valueReference="497" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 499 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[49]" valueReference="498" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 500 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[50]" valueReference="499" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 501 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[51]" valueReference="500" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 502 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[52]" valueReference="501" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 503 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[53]" valueReference="502" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 504 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[54]" valueReference="503" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 505 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[55]" valueReference="504" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 506 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[56]" valueReference="505" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 507 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[57]" valueReference="506" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 508 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[58]" valueReference="507" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 509 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[59]" valueReference="508" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 510 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[60]" valueReference="509" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 511 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[61]" valueReference="510" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 512 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[62]" valueReference="511" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 513 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[63]" valueReference="512" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 514 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[64]" valueReference="513" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 515 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[65]" valueReference="514" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 516 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[66]" valueReference="515" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 517 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[67]" valueReference="516" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 518 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[68]" valueReference="517" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 519 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[69]" valueReference="518" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 520 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[70]" valueReference="519" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 521 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[71]" valueReference="520" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 522 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[72]" valueReference="521" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 523 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[73]" valueReference="522" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 524 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[74]" valueReference="523" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 525 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[75]" valueReference="524" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 526 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[76]" valueReference="525" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 527 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[77]" valueReference="526" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 528 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[78]" valueReference="527" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 529 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[79]" valueReference="528" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 530 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[80]" valueReference="529" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 531 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[81]" valueReference="530" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 532 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[82]" valueReference="531" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 533 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[83]" valueReference="532" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 534 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[84]" valueReference="533" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 535 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[85]" valueReference="534" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 536 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[86]" valueReference="535" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 537 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[87]" valueReference="536" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 538 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[88]" valueReference="537" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 539 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[89]" valueReference="538" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 540 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[90]" valueReference="539" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 541 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[91]" valueReference="540" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 542 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[92]" valueReference="541" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 543 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[93]" valueReference="542" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 544 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[94]" valueReference="543" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 545 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[95]" valueReference="544" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 546 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[96]" valueReference="545" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 547 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[97]" valueReference="546" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 548 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[98]" valueReference="547" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 549 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[99]" valueReference="548" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 550 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[100]" valueReference="549" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 551 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[101]" valueReference="550" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 552 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[102]" valueReference="551" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 553 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[103]" valueReference="552" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 554 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[104]" valueReference="553" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 555 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[105]" valueReference="554" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 556 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[106]" valueReference="555" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 557 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[107]" valueReference="556" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 558 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[108]" valueReference="557" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 559 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[109]" valueReference="558" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 560 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[110]" valueReference="559" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 561 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[111]" valueReference="560" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 562 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[112]" valueReference="561" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 563 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[113]" valueReference="562" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 564 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[114]" valueReference="563" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 565 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[115]" valueReference="564" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 566 -->
    <ScalarVariable name="wheelset[2].left.wear_depth[116]" valueReference="565" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 567 -->
    <ScalarVariable name="wheelset[2].right.P" valueReference="566" description="Vertical wheel-rail force (wheel on rail, track z, + down on the rail)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 568 -->
    <ScalarVariable name="wheelset[2].right.Q" valueReference="567" description="Lateral wheel-rail force (wheel on rail, + towards the field side)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 569 -->
    <ScalarVariable name="wheelset[2].right.derailment_coefficient" valueReference="568" description="Derailment coefficient Q/P" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 570 -->
    <ScalarVariable name="wheelset[2].right.creep_force_long" valueReference="569" description="Total longitudinal creep force on the wheel (contact axes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 571 -->
    <ScalarVariable name="wheelset[2].right.creep_force_lat" valueReference="570" description="Total lateral creep force on the wheel (contact axes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 572 -->
    <ScalarVariable name="wheelset[2].right.creepage_long" valueReference="571" description="Longitudinal creepage of the main contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 573 -->
    <ScalarVariable name="wheelset[2].right.creepage_lat" valueReference="572" description="Lateral creepage of the main contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 574 -->
    <ScalarVariable name="wheelset[2].right.spin" valueReference="573" description="Spin creepage of the main contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <!-- index 575 -->
    <ScalarVariable name="wheelset[2].right.contact_count" valueReference="574" description="Number of contact points of the wheel" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 576 -->
    <ScalarVariable name="wheelset[2].right.normal_force" valueReference="575" description="Normal force of the main contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 577 -->
    <ScalarVariable name="wheelset[2].right.contact_a" valueReference="576" description="Main contact: semi-axis along the rolling direction" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 578 -->
    <ScalarVariable name="wheelset[2].right.contact_b" valueReference="577" description="Main contact: lateral semi-axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 579 -->
    <ScalarVariable name="wheelset[2].right.contact_angle" valueReference="578" description="Main contact: contact angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 580 -->
    <ScalarVariable name="wheelset[2].right.contact_position" valueReference="579" description="Main contact: wheel profile coordinate s_w (+ towards the flange)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 581 -->
    <ScalarVariable name="wheelset[2].right.rail_y" valueReference="580" description="Rail lateral displacement at the contact, total = rail_elastic_y + irregularity_y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 582 -->
    <ScalarVariable name="wheelset[2].right.rail_z" valueReference="581" description="Rail vertical displacement at the contact, total = rail_elastic_z + irregularity_z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 583 -->
    <ScalarVariable name="wheelset[2].right.rail_roll" valueReference="582" description="Rail roll at the contact (elastic only: the irregularities do not roll the rail; = rail_elastic_roll)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="mrad"/>
    </ScalarVariable>
    <!-- index 584 -->
    <ScalarVariable name="wheelset[2].right.wear_number" valueReference="583" description="Wear number T gamma summed over the wheel&apos;s contacts" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 585 -->
    <ScalarVariable name="wheelset[2].right.wear_area" valueReference="584" description="Accumulated wear area of the wheel profile" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- index 586 -->
    <ScalarVariable name="wheelset[2].right.wear_depth_max" valueReference="585" description="Maximum accumulated wear depth" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 587 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[1]" valueReference="586" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 588 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[2]" valueReference="587" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 589 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[3]" valueReference="588" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 590 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[4]" valueReference="589" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 591 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[5]" valueReference="590" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 592 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[6]" valueReference="591" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 593 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[7]" valueReference="592" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 594 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[8]" valueReference="593" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 595 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[9]" valueReference="594" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 596 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[10]" valueReference="595" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 597 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[11]" valueReference="596" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 598 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[12]" valueReference="597" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 599 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[13]" valueReference="598" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 600 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[14]" valueReference="599" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 601 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[15]" valueReference="600" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 602 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[16]" valueReference="601" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 603 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[17]" valueReference="602" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 604 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[18]" valueReference="603" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 605 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[19]" valueReference="604" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 606 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[20]" valueReference="605" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 607 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[21]" valueReference="606" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 608 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[22]" valueReference="607" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 609 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[23]" valueReference="608" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 610 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[24]" valueReference="609" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 611 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[25]" valueReference="610" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 612 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[26]" valueReference="611" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 613 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[27]" valueReference="612" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 614 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[28]" valueReference="613" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 615 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[29]" valueReference="614" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 616 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[30]" valueReference="615" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 617 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[31]" valueReference="616" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 618 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[32]" valueReference="617" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 619 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[33]" valueReference="618" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 620 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[34]" valueReference="619" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 621 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[35]" valueReference="620" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 622 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[36]" valueReference="621" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 623 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[37]" valueReference="622" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 624 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[38]" valueReference="623" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 625 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[39]" valueReference="624" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 626 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[40]" valueReference="625" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 627 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[41]" valueReference="626" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 628 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[42]" valueReference="627" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 629 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[43]" valueReference="628" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 630 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[44]" valueReference="629" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 631 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[45]" valueReference="630" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 632 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[46]" valueReference="631" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 633 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[47]" valueReference="632" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 634 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[48]" valueReference="633" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 635 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[49]" valueReference="634" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 636 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[50]" valueReference="635" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 637 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[51]" valueReference="636" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 638 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[52]" valueReference="637" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 639 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[53]" valueReference="638" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 640 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[54]" valueReference="639" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 641 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[55]" valueReference="640" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 642 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[56]" valueReference="641" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 643 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[57]" valueReference="642" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 644 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[58]" valueReference="643" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 645 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[59]" valueReference="644" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 646 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[60]" valueReference="645" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 647 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[61]" valueReference="646" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 648 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[62]" valueReference="647" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 649 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[63]" valueReference="648" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 650 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[64]" valueReference="649" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 651 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[65]" valueReference="650" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 652 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[66]" valueReference="651" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 653 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[67]" valueReference="652" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 654 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[68]" valueReference="653" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 655 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[69]" valueReference="654" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 656 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[70]" valueReference="655" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 657 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[71]" valueReference="656" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 658 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[72]" valueReference="657" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 659 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[73]" valueReference="658" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 660 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[74]" valueReference="659" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 661 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[75]" valueReference="660" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 662 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[76]" valueReference="661" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 663 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[77]" valueReference="662" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 664 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[78]" valueReference="663" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 665 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[79]" valueReference="664" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 666 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[80]" valueReference="665" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 667 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[81]" valueReference="666" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 668 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[82]" valueReference="667" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 669 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[83]" valueReference="668" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 670 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[84]" valueReference="669" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 671 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[85]" valueReference="670" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 672 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[86]" valueReference="671" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 673 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[87]" valueReference="672" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 674 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[88]" valueReference="673" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 675 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[89]" valueReference="674" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 676 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[90]" valueReference="675" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 677 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[91]" valueReference="676" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 678 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[92]" valueReference="677" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 679 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[93]" valueReference="678" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 680 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[94]" valueReference="679" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 681 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[95]" valueReference="680" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 682 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[96]" valueReference="681" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 683 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[97]" valueReference="682" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 684 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[98]" valueReference="683" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 685 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[99]" valueReference="684" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 686 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[100]" valueReference="685" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 687 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[101]" valueReference="686" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 688 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[102]" valueReference="687" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 689 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[103]" valueReference="688" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 690 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[104]" valueReference="689" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 691 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[105]" valueReference="690" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 692 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[106]" valueReference="691" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 693 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[107]" valueReference="692" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 694 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[108]" valueReference="693" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 695 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[109]" valueReference="694" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 696 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[110]" valueReference="695" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 697 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[111]" valueReference="696" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 698 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[112]" valueReference="697" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 699 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[113]" valueReference="698" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 700 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[114]" valueReference="699" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 701 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[115]" valueReference="700" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 702 -->
    <ScalarVariable name="wheelset[2].right.wear_depth[116]" valueReference="701" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 703 -->
    <ScalarVariable name="wheelset[3].y" valueReference="702" description="Wheelset lateral displacement relative to the track centre line (+ left)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 704 -->
    <ScalarVariable name="wheelset[3].yaw" valueReference="703" description="Wheelset yaw angle relative to the track (+ nose left)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="mrad"/>
    </ScalarVariable>
    <!-- index 705 -->
    <ScalarVariable name="wheelset[3].angular_velocity" valueReference="704" description="Wheelset spin speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 706 -->
    <ScalarVariable name="wheelset[3].unloading_ratio" valueReference="705" description="Max over both wheels of (P_static - P)/P_static, 0 if none" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 707 -->
    <ScalarVariable name="wheelset[3].gauge_widening" valueReference="706" description="Dynamic gauge widening under the wheelset (0 on rigid track)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 708 -->
    <ScalarVariable name="wheelset[3].left.P" valueReference="707" description="Vertical wheel-rail force (wheel on rail, track z, + down on the rail)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 709 -->
    <ScalarVariable name="wheelset[3].left.Q" valueReference="708" description="Lateral wheel-rail force (wheel on rail, + towards the field side)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 710 -->
    <ScalarVariable name="wheelset[3].left.derailment_coefficient" valueReference="709" description="Derailment coefficient Q/P" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 711 -->
    <ScalarVariable name="wheelset[3].left.creep_force_long" valueReference="710" description="Total longitudinal creep force on the wheel (contact axes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 712 -->
    <ScalarVariable name="wheelset[3].left.creep_force_lat" valueReference="711" description="Total lateral creep force on the wheel (contact axes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 713 -->
    <ScalarVariable name="wheelset[3].left.creepage_long" valueReference="712" description="Longitudinal creepage of the main contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 714 -->
    <ScalarVariable name="wheelset[3].left.creepage_lat" valueReference="713" description="Lateral creepage of the main contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 715 -->
    <ScalarVariable name="wheelset[3].left.spin" valueReference="714" description="Spin creepage of the main contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <!-- index 716 -->
    <ScalarVariable name="wheelset[3].left.contact_count" valueReference="715" description="Number of contact points of the wheel" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 717 -->
    <ScalarVariable name="wheelset[3].left.normal_force" valueReference="716" description="Normal force of the main contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 718 -->
    <ScalarVariable name="wheelset[3].left.contact_a" valueReference="717" description="Main contact: semi-axis along the rolling direction" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 719 -->
    <ScalarVariable name="wheelset[3].left.contact_b" valueReference="718" description="Main contact: lateral semi-axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 720 -->
    <ScalarVariable name="wheelset[3].left.contact_angle" valueReference="719" description="Main contact: contact angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 721 -->
    <ScalarVariable name="wheelset[3].left.contact_position" valueReference="720" description="Main contact: wheel profile coordinate s_w (+ towards the flange)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 722 -->
    <ScalarVariable name="wheelset[3].left.rail_y" valueReference="721" description="Rail lateral displacement at the contact, total = rail_elastic_y + irregularity_y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 723 -->
    <ScalarVariable name="wheelset[3].left.rail_z" valueReference="722" description="Rail vertical displacement at the contact, total = rail_elastic_z + irregularity_z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 724 -->
    <ScalarVariable name="wheelset[3].left.rail_roll" valueReference="723" description="Rail roll at the contact (elastic only: the irregularities do not roll the rail; = rail_elastic_roll)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="mrad"/>
    </ScalarVariable>
    <!-- index 725 -->
    <ScalarVariable name="wheelset[3].left.wear_number" valueReference="724" description="Wear number T gamma summed over the wheel&apos;s contacts" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 726 -->
    <ScalarVariable name="wheelset[3].left.wear_area" valueReference="725" description="Accumulated wear area of the wheel profile" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- index 727 -->
    <ScalarVariable name="wheelset[3].left.wear_depth_max" valueReference="726" description="Maximum accumulated wear depth" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 728 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[1]" valueReference="727" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 729 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[2]" valueReference="728" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 730 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[3]" valueReference="729" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 731 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[4]" valueReference="730" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 732 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[5]" valueReference="731" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 733 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[6]" valueReference="732" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 734 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[7]" valueReference="733" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 735 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[8]" valueReference="734" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 736 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[9]" valueReference="735" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 737 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[10]" valueReference="736" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 738 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[11]" valueReference="737" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 739 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[12]" valueReference="738" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 740 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[13]" valueReference="739" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 741 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[14]" valueReference="740" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 742 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[15]" valueReference="741" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 743 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[16]" valueReference="742" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 744 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[17]" valueReference="743" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 745 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[18]" valueReference="744" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 746 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[19]" valueReference="745" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 747 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[20]" valueReference="746" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 748 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[21]" valueReference="747" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 749 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[22]" valueReference="748" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 750 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[23]" valueReference="749" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 751 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[24]" valueReference="750" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 752 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[25]" valueReference="751" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 753 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[26]" valueReference="752" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 754 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[27]" valueReference="753" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 755 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[28]" valueReference="754" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 756 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[29]" valueReference="755" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 757 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[30]" valueReference="756" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 758 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[31]" valueReference="757" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 759 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[32]" valueReference="758" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 760 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[33]" valueReference="759" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 761 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[34]" valueReference="760" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 762 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[35]" valueReference="761" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 763 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[36]" valueReference="762" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 764 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[37]" valueReference="763" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 765 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[38]" valueReference="764" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 766 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[39]" valueReference="765" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 767 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[40]" valueReference="766" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 768 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[41]" valueReference="767" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 769 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[42]" valueReference="768" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 770 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[43]" valueReference="769" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 771 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[44]" valueReference="770" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 772 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[45]" valueReference="771" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 773 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[46]" valueReference="772" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 774 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[47]" valueReference="773" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 775 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[48]" valueReference="774" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 776 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[49]" valueReference="775" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 777 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[50]" valueReference="776" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 778 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[51]" valueReference="777" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 779 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[52]" valueReference="778" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 780 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[53]" valueReference="779" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 781 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[54]" valueReference="780" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 782 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[55]" valueReference="781" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 783 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[56]" valueReference="782" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 784 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[57]" valueReference="783" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 785 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[58]" valueReference="784" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 786 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[59]" valueReference="785" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 787 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[60]" valueReference="786" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 788 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[61]" valueReference="787" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 789 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[62]" valueReference="788" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 790 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[63]" valueReference="789" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 791 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[64]" valueReference="790" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 792 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[65]" valueReference="791" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 793 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[66]" valueReference="792" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 794 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[67]" valueReference="793" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 795 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[68]" valueReference="794" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 796 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[69]" valueReference="795" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 797 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[70]" valueReference="796" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 798 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[71]" valueReference="797" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 799 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[72]" valueReference="798" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 800 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[73]" valueReference="799" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 801 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[74]" valueReference="800" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 802 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[75]" valueReference="801" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 803 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[76]" valueReference="802" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 804 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[77]" valueReference="803" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 805 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[78]" valueReference="804" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 806 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[79]" valueReference="805" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 807 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[80]" valueReference="806" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 808 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[81]" valueReference="807" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 809 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[82]" valueReference="808" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 810 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[83]" valueReference="809" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 811 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[84]" valueReference="810" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 812 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[85]" valueReference="811" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 813 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[86]" valueReference="812" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 814 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[87]" valueReference="813" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 815 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[88]" valueReference="814" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 816 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[89]" valueReference="815" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 817 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[90]" valueReference="816" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 818 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[91]" valueReference="817" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 819 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[92]" valueReference="818" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 820 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[93]" valueReference="819" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 821 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[94]" valueReference="820" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 822 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[95]" valueReference="821" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 823 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[96]" valueReference="822" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 824 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[97]" valueReference="823" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 825 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[98]" valueReference="824" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 826 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[99]" valueReference="825" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 827 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[100]" valueReference="826" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 828 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[101]" valueReference="827" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 829 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[102]" valueReference="828" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 830 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[103]" valueReference="829" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 831 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[104]" valueReference="830" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 832 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[105]" valueReference="831" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 833 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[106]" valueReference="832" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 834 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[107]" valueReference="833" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 835 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[108]" valueReference="834" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 836 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[109]" valueReference="835" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 837 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[110]" valueReference="836" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 838 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[111]" valueReference="837" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 839 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[112]" valueReference="838" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 840 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[113]" valueReference="839" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 841 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[114]" valueReference="840" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 842 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[115]" valueReference="841" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 843 -->
    <ScalarVariable name="wheelset[3].left.wear_depth[116]" valueReference="842" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 844 -->
    <ScalarVariable name="wheelset[3].right.P" valueReference="843" description="Vertical wheel-rail force (wheel on rail, track z, + down on the rail)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 845 -->
    <ScalarVariable name="wheelset[3].right.Q" valueReference="844" description="Lateral wheel-rail force (wheel on rail, + towards the field side)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 846 -->
    <ScalarVariable name="wheelset[3].right.derailment_coefficient" valueReference="845" description="Derailment coefficient Q/P" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 847 -->
    <ScalarVariable name="wheelset[3].right.creep_force_long" valueReference="846" description="Total longitudinal creep force on the wheel (contact axes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 848 -->
    <ScalarVariable name="wheelset[3].right.creep_force_lat" valueReference="847" description="Total lateral creep force on the wheel (contact axes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 849 -->
    <ScalarVariable name="wheelset[3].right.creepage_long" valueReference="848" description="Longitudinal creepage of the main contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 850 -->
    <ScalarVariable name="wheelset[3].right.creepage_lat" valueReference="849" description="Lateral creepage of the main contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 851 -->
    <ScalarVariable name="wheelset[3].right.spin" valueReference="850" description="Spin creepage of the main contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <!-- index 852 -->
    <ScalarVariable name="wheelset[3].right.contact_count" valueReference="851" description="Number of contact points of the wheel" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 853 -->
    <ScalarVariable name="wheelset[3].right.normal_force" valueReference="852" description="Normal force of the main contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 854 -->
    <ScalarVariable name="wheelset[3].right.contact_a" valueReference="853" description="Main contact: semi-axis along the rolling direction" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 855 -->
    <ScalarVariable name="wheelset[3].right.contact_b" valueReference="854" description="Main contact: lateral semi-axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 856 -->
    <ScalarVariable name="wheelset[3].right.contact_angle" valueReference="855" description="Main contact: contact angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 857 -->
    <ScalarVariable name="wheelset[3].right.contact_position" valueReference="856" description="Main contact: wheel profile coordinate s_w (+ towards the flange)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 858 -->
    <ScalarVariable name="wheelset[3].right.rail_y" valueReference="857" description="Rail lateral displacement at the contact, total = rail_elastic_y + irregularity_y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 859 -->
    <ScalarVariable name="wheelset[3].right.rail_z" valueReference="858" description="Rail vertical displacement at the contact, total = rail_elastic_z + irregularity_z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 860 -->
    <ScalarVariable name="wheelset[3].right.rail_roll" valueReference="859" description="Rail roll at the contact (elastic only: the irregularities do not roll the rail; = rail_elastic_roll)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="mrad"/>
    </ScalarVariable>
    <!-- index 861 -->
    <ScalarVariable name="wheelset[3].right.wear_number" valueReference="860" description="Wear number T gamma summed over the wheel&apos;s contacts" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 862 -->
    <ScalarVariable name="wheelset[3].right.wear_area" valueReference="861" description="Accumulated wear area of the wheel profile" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- index 863 -->
    <ScalarVariable name="wheelset[3].right.wear_depth_max" valueReference="862" description="Maximum accumulated wear depth" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 864 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[1]" valueReference="863" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 865 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[2]" valueReference="864" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 866 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[3]" valueReference="865" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 867 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[4]" valueReference="866" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 868 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[5]" valueReference="867" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 869 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[6]" valueReference="868" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 870 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[7]" valueReference="869" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 871 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[8]" valueReference="870" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 872 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[9]" valueReference="871" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 873 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[10]" valueReference="872" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 874 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[11]" valueReference="873" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 875 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[12]" valueReference="874" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 876 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[13]" valueReference="875" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 877 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[14]" valueReference="876" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 878 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[15]" valueReference="877" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 879 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[16]" valueReference="878" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 880 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[17]" valueReference="879" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 881 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[18]" valueReference="880" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 882 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[19]" valueReference="881" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 883 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[20]" valueReference="882" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 884 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[21]" valueReference="883" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 885 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[22]" valueReference="884" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 886 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[23]" valueReference="885" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 887 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[24]" valueReference="886" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 888 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[25]" valueReference="887" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 889 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[26]" valueReference="888" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 890 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[27]" valueReference="889" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 891 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[28]" valueReference="890" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 892 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[29]" valueReference="891" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 893 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[30]" valueReference="892" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 894 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[31]" valueReference="893" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 895 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[32]" valueReference="894" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 896 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[33]" valueReference="895" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 897 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[34]" valueReference="896" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 898 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[35]" valueReference="897" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 899 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[36]" valueReference="898" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 900 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[37]" valueReference="899" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 901 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[38]" valueReference="900" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 902 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[39]" valueReference="901" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 903 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[40]" valueReference="902" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 904 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[41]" valueReference="903" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 905 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[42]" valueReference="904" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 906 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[43]" valueReference="905" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 907 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[44]" valueReference="906" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 908 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[45]" valueReference="907" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 909 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[46]" valueReference="908" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 910 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[47]" valueReference="909" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 911 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[48]" valueReference="910" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 912 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[49]" valueReference="911" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 913 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[50]" valueReference="912" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 914 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[51]" valueReference="913" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 915 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[52]" valueReference="914" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 916 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[53]" valueReference="915" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 917 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[54]" valueReference="916" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 918 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[55]" valueReference="917" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 919 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[56]" valueReference="918" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 920 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[57]" valueReference="919" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 921 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[58]" valueReference="920" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 922 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[59]" valueReference="921" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 923 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[60]" valueReference="922" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 924 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[61]" valueReference="923" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 925 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[62]" valueReference="924" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 926 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[63]" valueReference="925" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 927 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[64]" valueReference="926" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 928 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[65]" valueReference="927" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 929 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[66]" valueReference="928" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 930 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[67]" valueReference="929" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 931 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[68]" valueReference="930" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 932 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[69]" valueReference="931" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 933 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[70]" valueReference="932" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 934 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[71]" valueReference="933" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 935 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[72]" valueReference="934" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 936 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[73]" valueReference="935" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 937 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[74]" valueReference="936" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 938 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[75]" valueReference="937" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 939 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[76]" valueReference="938" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 940 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[77]" valueReference="939" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 941 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[78]" valueReference="940" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 942 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[79]" valueReference="941" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 943 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[80]" valueReference="942" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 944 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[81]" valueReference="943" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 945 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[82]" valueReference="944" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 946 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[83]" valueReference="945" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 947 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[84]" valueReference="946" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 948 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[85]" valueReference="947" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 949 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[86]" valueReference="948" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 950 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[87]" valueReference="949" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 951 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[88]" valueReference="950" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 952 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[89]" valueReference="951" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 953 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[90]" valueReference="952" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 954 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[91]" valueReference="953" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 955 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[92]" valueReference="954" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 956 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[93]" valueReference="955" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 957 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[94]" valueReference="956" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 958 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[95]" valueReference="957" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 959 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[96]" valueReference="958" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 960 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[97]" valueReference="959" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 961 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[98]" valueReference="960" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 962 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[99]" valueReference="961" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 963 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[100]" valueReference="962" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 964 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[101]" valueReference="963" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 965 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[102]" valueReference="964" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 966 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[103]" valueReference="965" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 967 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[104]" valueReference="966" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 968 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[105]" valueReference="967" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 969 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[106]" valueReference="968" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 970 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[107]" valueReference="969" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 971 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[108]" valueReference="970" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 972 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[109]" valueReference="971" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 973 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[110]" valueReference="972" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 974 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[111]" valueReference="973" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 975 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[112]" valueReference="974" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 976 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[113]" valueReference="975" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 977 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[114]" valueReference="976" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 978 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[115]" valueReference="977" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 979 -->
    <ScalarVariable name="wheelset[3].right.wear_depth[116]" valueReference="978" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 980 -->
    <ScalarVariable name="wheelset[4].y" valueReference="979" description="Wheelset lateral displacement relative to the track centre line (+ left)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 981 -->
    <ScalarVariable name="wheelset[4].yaw" valueReference="980" description="Wheelset yaw angle relative to the track (+ nose left)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="mrad"/>
    </ScalarVariable>
    <!-- index 982 -->
    <ScalarVariable name="wheelset[4].angular_velocity" valueReference="981" description="Wheelset spin speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 983 -->
    <ScalarVariable name="wheelset[4].unloading_ratio" valueReference="982" description="Max over both wheels of (P_static - P)/P_static, 0 if none" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 984 -->
    <ScalarVariable name="wheelset[4].gauge_widening" valueReference="983" description="Dynamic gauge widening under the wheelset (0 on rigid track)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 985 -->
    <ScalarVariable name="wheelset[4].left.P" valueReference="984" description="Vertical wheel-rail force (wheel on rail, track z, + down on the rail)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 986 -->
    <ScalarVariable name="wheelset[4].left.Q" valueReference="985" description="Lateral wheel-rail force (wheel on rail, + towards the field side)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 987 -->
    <ScalarVariable name="wheelset[4].left.derailment_coefficient" valueReference="986" description="Derailment coefficient Q/P" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 988 -->
    <ScalarVariable name="wheelset[4].left.creep_force_long" valueReference="987" description="Total longitudinal creep force on the wheel (contact axes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 989 -->
    <ScalarVariable name="wheelset[4].left.creep_force_lat" valueReference="988" description="Total lateral creep force on the wheel (contact axes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 990 -->
    <ScalarVariable name="wheelset[4].left.creepage_long" valueReference="989" description="Longitudinal creepage of the main contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 991 -->
    <ScalarVariable name="wheelset[4].left.creepage_lat" valueReference="990" description="Lateral creepage of the main contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 992 -->
    <ScalarVariable name="wheelset[4].left.spin" valueReference="991" description="Spin creepage of the main contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <!-- index 993 -->
    <ScalarVariable name="wheelset[4].left.contact_count" valueReference="992" description="Number of contact points of the wheel" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 994 -->
    <ScalarVariable name="wheelset[4].left.normal_force" valueReference="993" description="Normal force of the main contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 995 -->
    <ScalarVariable name="wheelset[4].left.contact_a" valueReference="994" description="Main contact: semi-axis along the rolling direction" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 996 -->
    <ScalarVariable name="wheelset[4].left.contact_b" valueReference="995" description="Main contact: lateral semi-axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 997 -->
    <ScalarVariable name="wheelset[4].left.contact_angle" valueReference="996" description="Main contact: contact angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 998 -->
    <ScalarVariable name="wheelset[4].left.contact_position" valueReference="997" description="Main contact: wheel profile coordinate s_w (+ towards the flange)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 999 -->
    <ScalarVariable name="wheelset[4].left.rail_y" valueReference="998" description="Rail lateral displacement at the contact, total = rail_elastic_y + irregularity_y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1000 -->
    <ScalarVariable name="wheelset[4].left.rail_z" valueReference="999" description="Rail vertical displacement at the contact, total = rail_elastic_z + irregularity_z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1001 -->
    <ScalarVariable name="wheelset[4].left.rail_roll" valueReference="1000" description="Rail roll at the contact (elastic only: the irregularities do not roll the rail; = rail_elastic_roll)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="mrad"/>
    </ScalarVariable>
    <!-- index 1002 -->
    <ScalarVariable name="wheelset[4].left.wear_number" valueReference="1001" description="Wear number T gamma summed over the wheel&apos;s contacts" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 1003 -->
    <ScalarVariable name="wheelset[4].left.wear_area" valueReference="1002" description="Accumulated wear area of the wheel profile" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- index 1004 -->
    <ScalarVariable name="wheelset[4].left.wear_depth_max" valueReference="1003" description="Maximum accumulated wear depth" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1005 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[1]" valueReference="1004" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1006 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[2]" valueReference="1005" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1007 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[3]" valueReference="1006" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1008 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[4]" valueReference="1007" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1009 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[5]" valueReference="1008" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1010 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[6]" valueReference="1009" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1011 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[7]" valueReference="1010" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1012 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[8]" valueReference="1011" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1013 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[9]" valueReference="1012" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1014 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[10]" valueReference="1013" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1015 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[11]" valueReference="1014" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1016 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[12]" valueReference="1015" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1017 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[13]" valueReference="1016" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1018 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[14]" valueReference="1017" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1019 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[15]" valueReference="1018" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1020 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[16]" valueReference="1019" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1021 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[17]" valueReference="1020" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1022 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[18]" valueReference="1021" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1023 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[19]" valueReference="1022" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1024 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[20]" valueReference="1023" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1025 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[21]" valueReference="1024" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1026 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[22]" valueReference="1025" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1027 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[23]" valueReference="1026" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1028 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[24]" valueReference="1027" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1029 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[25]" valueReference="1028" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1030 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[26]" valueReference="1029" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1031 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[27]" valueReference="1030" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1032 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[28]" valueReference="1031" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1033 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[29]" valueReference="1032" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1034 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[30]" valueReference="1033" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1035 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[31]" valueReference="1034" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1036 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[32]" valueReference="1035" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1037 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[33]" valueReference="1036" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1038 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[34]" valueReference="1037" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1039 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[35]" valueReference="1038" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1040 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[36]" valueReference="1039" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1041 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[37]" valueReference="1040" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1042 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[38]" valueReference="1041" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1043 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[39]" valueReference="1042" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1044 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[40]" valueReference="1043" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1045 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[41]" valueReference="1044" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1046 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[42]" valueReference="1045" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1047 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[43]" valueReference="1046" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1048 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[44]" valueReference="1047" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1049 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[45]" valueReference="1048" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1050 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[46]" valueReference="1049" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1051 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[47]" valueReference="1050" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1052 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[48]" valueReference="1051" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1053 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[49]" valueReference="1052" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1054 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[50]" valueReference="1053" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1055 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[51]" valueReference="1054" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1056 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[52]" valueReference="1055" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1057 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[53]" valueReference="1056" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1058 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[54]" valueReference="1057" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1059 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[55]" valueReference="1058" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1060 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[56]" valueReference="1059" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1061 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[57]" valueReference="1060" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1062 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[58]" valueReference="1061" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1063 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[59]" valueReference="1062" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1064 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[60]" valueReference="1063" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1065 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[61]" valueReference="1064" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1066 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[62]" valueReference="1065" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1067 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[63]" valueReference="1066" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1068 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[64]" valueReference="1067" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1069 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[65]" valueReference="1068" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1070 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[66]" valueReference="1069" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1071 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[67]" valueReference="1070" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1072 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[68]" valueReference="1071" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1073 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[69]" valueReference="1072" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1074 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[70]" valueReference="1073" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1075 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[71]" valueReference="1074" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1076 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[72]" valueReference="1075" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1077 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[73]" valueReference="1076" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1078 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[74]" valueReference="1077" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1079 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[75]" valueReference="1078" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1080 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[76]" valueReference="1079" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1081 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[77]" valueReference="1080" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1082 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[78]" valueReference="1081" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1083 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[79]" valueReference="1082" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1084 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[80]" valueReference="1083" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1085 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[81]" valueReference="1084" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1086 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[82]" valueReference="1085" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1087 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[83]" valueReference="1086" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1088 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[84]" valueReference="1087" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1089 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[85]" valueReference="1088" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1090 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[86]" valueReference="1089" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1091 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[87]" valueReference="1090" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1092 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[88]" valueReference="1091" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1093 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[89]" valueReference="1092" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1094 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[90]" valueReference="1093" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1095 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[91]" valueReference="1094" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1096 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[92]" valueReference="1095" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1097 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[93]" valueReference="1096" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1098 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[94]" valueReference="1097" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1099 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[95]" valueReference="1098" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1100 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[96]" valueReference="1099" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1101 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[97]" valueReference="1100" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1102 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[98]" valueReference="1101" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1103 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[99]" valueReference="1102" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1104 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[100]" valueReference="1103" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1105 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[101]" valueReference="1104" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1106 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[102]" valueReference="1105" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1107 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[103]" valueReference="1106" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1108 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[104]" valueReference="1107" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1109 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[105]" valueReference="1108" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1110 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[106]" valueReference="1109" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1111 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[107]" valueReference="1110" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1112 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[108]" valueReference="1111" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1113 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[109]" valueReference="1112" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1114 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[110]" valueReference="1113" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1115 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[111]" valueReference="1114" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1116 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[112]" valueReference="1115" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1117 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[113]" valueReference="1116" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1118 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[114]" valueReference="1117" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1119 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[115]" valueReference="1118" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1120 -->
    <ScalarVariable name="wheelset[4].left.wear_depth[116]" valueReference="1119" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1121 -->
    <ScalarVariable name="wheelset[4].right.P" valueReference="1120" description="Vertical wheel-rail force (wheel on rail, track z, + down on the rail)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 1122 -->
    <ScalarVariable name="wheelset[4].right.Q" valueReference="1121" description="Lateral wheel-rail force (wheel on rail, + towards the field side)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 1123 -->
    <ScalarVariable name="wheelset[4].right.derailment_coefficient" valueReference="1122" description="Derailment coefficient Q/P" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1124 -->
    <ScalarVariable name="wheelset[4].right.creep_force_long" valueReference="1123" description="Total longitudinal creep force on the wheel (contact axes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 1125 -->
    <ScalarVariable name="wheelset[4].right.creep_force_lat" valueReference="1124" description="Total lateral creep force on the wheel (contact axes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 1126 -->
    <ScalarVariable name="wheelset[4].right.creepage_long" valueReference="1125" description="Longitudinal creepage of the main contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1127 -->
    <ScalarVariable name="wheelset[4].right.creepage_lat" valueReference="1126" description="Lateral creepage of the main contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1128 -->
    <ScalarVariable name="wheelset[4].right.spin" valueReference="1127" description="Spin creepage of the main contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <!-- index 1129 -->
    <ScalarVariable name="wheelset[4].right.contact_count" valueReference="1128" description="Number of contact points of the wheel" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 1130 -->
    <ScalarVariable name="wheelset[4].right.normal_force" valueReference="1129" description="Normal force of the main contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 1131 -->
    <ScalarVariable name="wheelset[4].right.contact_a" valueReference="1130" description="Main contact: semi-axis along the rolling direction" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1132 -->
    <ScalarVariable name="wheelset[4].right.contact_b" valueReference="1131" description="Main contact: lateral semi-axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1133 -->
    <ScalarVariable name="wheelset[4].right.contact_angle" valueReference="1132" description="Main contact: contact angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 1134 -->
    <ScalarVariable name="wheelset[4].right.contact_position" valueReference="1133" description="Main contact: wheel profile coordinate s_w (+ towards the flange)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1135 -->
    <ScalarVariable name="wheelset[4].right.rail_y" valueReference="1134" description="Rail lateral displacement at the contact, total = rail_elastic_y + irregularity_y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1136 -->
    <ScalarVariable name="wheelset[4].right.rail_z" valueReference="1135" description="Rail vertical displacement at the contact, total = rail_elastic_z + irregularity_z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1137 -->
    <ScalarVariable name="wheelset[4].right.rail_roll" valueReference="1136" description="Rail roll at the contact (elastic only: the irregularities do not roll the rail; = rail_elastic_roll)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="mrad"/>
    </ScalarVariable>
    <!-- index 1138 -->
    <ScalarVariable name="wheelset[4].right.wear_number" valueReference="1137" description="Wear number T gamma summed over the wheel&apos;s contacts" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 1139 -->
    <ScalarVariable name="wheelset[4].right.wear_area" valueReference="1138" description="Accumulated wear area of the wheel profile" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- index 1140 -->
    <ScalarVariable name="wheelset[4].right.wear_depth_max" valueReference="1139" description="Maximum accumulated wear depth" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1141 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[1]" valueReference="1140" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1142 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[2]" valueReference="1141" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1143 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[3]" valueReference="1142" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1144 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[4]" valueReference="1143" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1145 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[5]" valueReference="1144" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1146 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[6]" valueReference="1145" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1147 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[7]" valueReference="1146" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1148 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[8]" valueReference="1147" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1149 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[9]" valueReference="1148" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1150 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[10]" valueReference="1149" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1151 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[11]" valueReference="1150" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1152 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[12]" valueReference="1151" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1153 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[13]" valueReference="1152" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1154 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[14]" valueReference="1153" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1155 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[15]" valueReference="1154" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1156 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[16]" valueReference="1155" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1157 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[17]" valueReference="1156" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1158 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[18]" valueReference="1157" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1159 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[19]" valueReference="1158" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1160 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[20]" valueReference="1159" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1161 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[21]" valueReference="1160" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1162 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[22]" valueReference="1161" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1163 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[23]" valueReference="1162" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1164 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[24]" valueReference="1163" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1165 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[25]" valueReference="1164" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1166 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[26]" valueReference="1165" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1167 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[27]" valueReference="1166" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1168 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[28]" valueReference="1167" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1169 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[29]" valueReference="1168" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1170 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[30]" valueReference="1169" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1171 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[31]" valueReference="1170" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1172 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[32]" valueReference="1171" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1173 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[33]" valueReference="1172" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1174 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[34]" valueReference="1173" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1175 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[35]" valueReference="1174" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1176 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[36]" valueReference="1175" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1177 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[37]" valueReference="1176" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1178 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[38]" valueReference="1177" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1179 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[39]" valueReference="1178" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1180 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[40]" valueReference="1179" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1181 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[41]" valueReference="1180" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1182 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[42]" valueReference="1181" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1183 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[43]" valueReference="1182" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1184 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[44]" valueReference="1183" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1185 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[45]" valueReference="1184" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1186 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[46]" valueReference="1185" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1187 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[47]" valueReference="1186" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1188 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[48]" valueReference="1187" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1189 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[49]" valueReference="1188" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1190 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[50]" valueReference="1189" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1191 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[51]" valueReference="1190" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1192 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[52]" valueReference="1191" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1193 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[53]" valueReference="1192" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1194 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[54]" valueReference="1193" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1195 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[55]" valueReference="1194" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1196 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[56]" valueReference="1195" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1197 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[57]" valueReference="1196" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1198 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[58]" valueReference="1197" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1199 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[59]" valueReference="1198" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1200 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[60]" valueReference="1199" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1201 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[61]" valueReference="1200" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1202 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[62]" valueReference="1201" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1203 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[63]" valueReference="1202" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1204 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[64]" valueReference="1203" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1205 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[65]" valueReference="1204" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1206 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[66]" valueReference="1205" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1207 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[67]" valueReference="1206" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1208 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[68]" valueReference="1207" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1209 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[69]" valueReference="1208" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1210 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[70]" valueReference="1209" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1211 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[71]" valueReference="1210" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1212 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[72]" valueReference="1211" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1213 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[73]" valueReference="1212" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1214 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[74]" valueReference="1213" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1215 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[75]" valueReference="1214" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1216 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[76]" valueReference="1215" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1217 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[77]" valueReference="1216" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1218 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[78]" valueReference="1217" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1219 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[79]" valueReference="1218" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1220 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[80]" valueReference="1219" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1221 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[81]" valueReference="1220" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1222 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[82]" valueReference="1221" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1223 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[83]" valueReference="1222" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1224 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[84]" valueReference="1223" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1225 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[85]" valueReference="1224" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1226 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[86]" valueReference="1225" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1227 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[87]" valueReference="1226" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1228 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[88]" valueReference="1227" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1229 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[89]" valueReference="1228" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1230 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[90]" valueReference="1229" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1231 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[91]" valueReference="1230" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1232 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[92]" valueReference="1231" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1233 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[93]" valueReference="1232" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1234 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[94]" valueReference="1233" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1235 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[95]" valueReference="1234" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1236 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[96]" valueReference="1235" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1237 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[97]" valueReference="1236" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1238 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[98]" valueReference="1237" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1239 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[99]" valueReference="1238" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1240 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[100]" valueReference="1239" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1241 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[101]" valueReference="1240" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1242 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[102]" valueReference="1241" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1243 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[103]" valueReference="1242" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1244 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[104]" valueReference="1243" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1245 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[105]" valueReference="1244" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1246 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[106]" valueReference="1245" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1247 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[107]" valueReference="1246" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1248 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[108]" valueReference="1247" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1249 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[109]" valueReference="1248" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1250 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[110]" valueReference="1249" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1251 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[111]" valueReference="1250" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1252 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[112]" valueReference="1251" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1253 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[113]" valueReference="1252" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1254 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[114]" valueReference="1253" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1255 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[115]" valueReference="1254" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1256 -->
    <ScalarVariable name="wheelset[4].right.wear_depth[116]" valueReference="1255" description="Accumulated wear depth at wear.grid[k]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 1257 -->
    <ScalarVariable name="wear.grid[1]" valueReference="1256" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.06"/>
    </ScalarVariable>
    <!-- index 1258 -->
    <ScalarVariable name="wear.grid[2]" valueReference="1257" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.059"/>
    </ScalarVariable>
    <!-- index 1259 -->
    <ScalarVariable name="wear.grid[3]" valueReference="1258" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.057999999999999996"/>
    </ScalarVariable>
    <!-- index 1260 -->
    <ScalarVariable name="wear.grid[4]" valueReference="1259" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.056999999999999995"/>
    </ScalarVariable>
    <!-- index 1261 -->
    <ScalarVariable name="wear.grid[5]" valueReference="1260" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.055999999999999994"/>
    </ScalarVariable>
    <!-- index 1262 -->
    <ScalarVariable name="wear.grid[6]" valueReference="1261" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.055"/>
    </ScalarVariable>
    <!-- index 1263 -->
    <ScalarVariable name="wear.grid[7]" valueReference="1262" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.054"/>
    </ScalarVariable>
    <!-- index 1264 -->
    <ScalarVariable name="wear.grid[8]" valueReference="1263" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.053"/>
    </ScalarVariable>
    <!-- index 1265 -->
    <ScalarVariable name="wear.grid[9]" valueReference="1264" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.052"/>
    </ScalarVariable>
    <!-- index 1266 -->
    <ScalarVariable name="wear.grid[10]" valueReference="1265" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.051"/>
    </ScalarVariable>
    <!-- index 1267 -->
    <ScalarVariable name="wear.grid[11]" valueReference="1266" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.049999999999999996"/>
    </ScalarVariable>
    <!-- index 1268 -->
    <ScalarVariable name="wear.grid[12]" valueReference="1267" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.049"/>
    </ScalarVariable>
    <!-- index 1269 -->
    <ScalarVariable name="wear.grid[13]" valueReference="1268" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.048"/>
    </ScalarVariable>
    <!-- index 1270 -->
    <ScalarVariable name="wear.grid[14]" valueReference="1269" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.047"/>
    </ScalarVariable>
    <!-- index 1271 -->
    <ScalarVariable name="wear.grid[15]" valueReference="1270" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.046"/>
    </ScalarVariable>
    <!-- index 1272 -->
    <ScalarVariable name="wear.grid[16]" valueReference="1271" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.045"/>
    </ScalarVariable>
    <!-- index 1273 -->
    <ScalarVariable name="wear.grid[17]" valueReference="1272" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.044"/>
    </ScalarVariable>
    <!-- index 1274 -->
    <ScalarVariable name="wear.grid[18]" valueReference="1273" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.043"/>
    </ScalarVariable>
    <!-- index 1275 -->
    <ScalarVariable name="wear.grid[19]" valueReference="1274" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.041999999999999996"/>
    </ScalarVariable>
    <!-- index 1276 -->
    <ScalarVariable name="wear.grid[20]" valueReference="1275" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.040999999999999995"/>
    </ScalarVariable>
    <!-- index 1277 -->
    <ScalarVariable name="wear.grid[21]" valueReference="1276" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.039999999999999994"/>
    </ScalarVariable>
    <!-- index 1278 -->
    <ScalarVariable name="wear.grid[22]" valueReference="1277" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.03899999999999999"/>
    </ScalarVariable>
    <!-- index 1279 -->
    <ScalarVariable name="wear.grid[23]" valueReference="1278" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.038"/>
    </ScalarVariable>
    <!-- index 1280 -->
    <ScalarVariable name="wear.grid[24]" valueReference="1279" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.037"/>
    </ScalarVariable>
    <!-- index 1281 -->
    <ScalarVariable name="wear.grid[25]" valueReference="1280" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.036"/>
    </ScalarVariable>
    <!-- index 1282 -->
    <ScalarVariable name="wear.grid[26]" valueReference="1281" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.034999999999999996"/>
    </ScalarVariable>
    <!-- index 1283 -->
    <ScalarVariable name="wear.grid[27]" valueReference="1282" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.033999999999999996"/>
    </ScalarVariable>
    <!-- index 1284 -->
    <ScalarVariable name="wear.grid[28]" valueReference="1283" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.033"/>
    </ScalarVariable>
    <!-- index 1285 -->
    <ScalarVariable name="wear.grid[29]" valueReference="1284" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.032"/>
    </ScalarVariable>
    <!-- index 1286 -->
    <ScalarVariable name="wear.grid[30]" valueReference="1285" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.030999999999999996"/>
    </ScalarVariable>
    <!-- index 1287 -->
    <ScalarVariable name="wear.grid[31]" valueReference="1286" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.03"/>
    </ScalarVariable>
    <!-- index 1288 -->
    <ScalarVariable name="wear.grid[32]" valueReference="1287" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.028999999999999998"/>
    </ScalarVariable>
    <!-- index 1289 -->
    <ScalarVariable name="wear.grid[33]" valueReference="1288" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.027999999999999997"/>
    </ScalarVariable>
    <!-- index 1290 -->
    <ScalarVariable name="wear.grid[34]" valueReference="1289" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.026999999999999996"/>
    </ScalarVariable>
    <!-- index 1291 -->
    <ScalarVariable name="wear.grid[35]" valueReference="1290" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.025999999999999995"/>
    </ScalarVariable>
    <!-- index 1292 -->
    <ScalarVariable name="wear.grid[36]" valueReference="1291" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.024999999999999994"/>
    </ScalarVariable>
    <!-- index 1293 -->
    <ScalarVariable name="wear.grid[37]" valueReference="1292" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.023999999999999994"/>
    </ScalarVariable>
    <!-- index 1294 -->
    <ScalarVariable name="wear.grid[38]" valueReference="1293" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.023"/>
    </ScalarVariable>
    <!-- index 1295 -->
    <ScalarVariable name="wear.grid[39]" valueReference="1294" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.022"/>
    </ScalarVariable>
    <!-- index 1296 -->
    <ScalarVariable name="wear.grid[40]" valueReference="1295" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.020999999999999998"/>
    </ScalarVariable>
    <!-- index 1297 -->
    <ScalarVariable name="wear.grid[41]" valueReference="1296" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.019999999999999997"/>
    </ScalarVariable>
    <!-- index 1298 -->
    <ScalarVariable name="wear.grid[42]" valueReference="1297" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.018999999999999996"/>
    </ScalarVariable>
    <!-- index 1299 -->
    <ScalarVariable name="wear.grid[43]" valueReference="1298" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.017999999999999995"/>
    </ScalarVariable>
    <!-- index 1300 -->
    <ScalarVariable name="wear.grid[44]" valueReference="1299" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.016999999999999994"/>
    </ScalarVariable>
    <!-- index 1301 -->
    <ScalarVariable name="wear.grid[45]" valueReference="1300" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.016"/>
    </ScalarVariable>
    <!-- index 1302 -->
    <ScalarVariable name="wear.grid[46]" valueReference="1301" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.015"/>
    </ScalarVariable>
    <!-- index 1303 -->
    <ScalarVariable name="wear.grid[47]" valueReference="1302" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.013999999999999999"/>
    </ScalarVariable>
    <!-- index 1304 -->
    <ScalarVariable name="wear.grid[48]" valueReference="1303" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.012999999999999998"/>
    </ScalarVariable>
    <!-- index 1305 -->
    <ScalarVariable name="wear.grid[49]" valueReference="1304" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.011999999999999997"/>
    </ScalarVariable>
    <!-- index 1306 -->
    <ScalarVariable name="wear.grid[50]" valueReference="1305" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.010999999999999996"/>
    </ScalarVariable>
    <!-- index 1307 -->
    <ScalarVariable name="wear.grid[51]" valueReference="1306" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.009999999999999995"/>
    </ScalarVariable>
    <!-- index 1308 -->
    <ScalarVariable name="wear.grid[52]" valueReference="1307" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.008999999999999994"/>
    </ScalarVariable>
    <!-- index 1309 -->
    <ScalarVariable name="wear.grid[53]" valueReference="1308" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.007999999999999993"/>
    </ScalarVariable>
    <!-- index 1310 -->
    <ScalarVariable name="wear.grid[54]" valueReference="1309" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.006999999999999999"/>
    </ScalarVariable>
    <!-- index 1311 -->
    <ScalarVariable name="wear.grid[55]" valueReference="1310" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.005999999999999998"/>
    </ScalarVariable>
    <!-- index 1312 -->
    <ScalarVariable name="wear.grid[56]" valueReference="1311" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0049999999999999975"/>
    </ScalarVariable>
    <!-- index 1313 -->
    <ScalarVariable name="wear.grid[57]" valueReference="1312" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.003999999999999997"/>
    </ScalarVariable>
    <!-- index 1314 -->
    <ScalarVariable name="wear.grid[58]" valueReference="1313" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0029999999999999957"/>
    </ScalarVariable>
    <!-- index 1315 -->
    <ScalarVariable name="wear.grid[59]" valueReference="1314" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.001999999999999995"/>
    </ScalarVariable>
    <!-- index 1316 -->
    <ScalarVariable name="wear.grid[60]" valueReference="1315" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.000999999999999994"/>
    </ScalarVariable>
    <!-- index 1317 -->
    <ScalarVariable name="wear.grid[61]" valueReference="1316" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0"/>
    </ScalarVariable>
    <!-- index 1318 -->
    <ScalarVariable name="wear.grid[62]" valueReference="1317" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0010000000000000009"/>
    </ScalarVariable>
    <!-- index 1319 -->
    <ScalarVariable name="wear.grid[63]" valueReference="1318" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0020000000000000018"/>
    </ScalarVariable>
    <!-- index 1320 -->
    <ScalarVariable name="wear.grid[64]" valueReference="1319" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0030000000000000027"/>
    </ScalarVariable>
    <!-- index 1321 -->
    <ScalarVariable name="wear.grid[65]" valueReference="1320" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0040000000000000036"/>
    </ScalarVariable>
    <!-- index 1322 -->
    <ScalarVariable name="wear.grid[66]" valueReference="1321" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0050000000000000044"/>
    </ScalarVariable>
    <!-- index 1323 -->
    <ScalarVariable name="wear.grid[67]" valueReference="1322" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.006000000000000005"/>
    </ScalarVariable>
    <!-- index 1324 -->
    <ScalarVariable name="wear.grid[68]" valueReference="1323" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.007000000000000006"/>
    </ScalarVariable>
    <!-- index 1325 -->
    <ScalarVariable name="wear.grid[69]" valueReference="1324" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.008000000000000007"/>
    </ScalarVariable>
    <!-- index 1326 -->
    <ScalarVariable name="wear.grid[70]" valueReference="1325" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.009000000000000008"/>
    </ScalarVariable>
    <!-- index 1327 -->
    <ScalarVariable name="wear.grid[71]" valueReference="1326" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.010000000000000009"/>
    </ScalarVariable>
    <!-- index 1328 -->
    <ScalarVariable name="wear.grid[72]" valueReference="1327" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.01100000000000001"/>
    </ScalarVariable>
    <!-- index 1329 -->
    <ScalarVariable name="wear.grid[73]" valueReference="1328" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.01200000000000001"/>
    </ScalarVariable>
    <!-- index 1330 -->
    <ScalarVariable name="wear.grid[74]" valueReference="1329" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.012999999999999998"/>
    </ScalarVariable>
    <!-- index 1331 -->
    <ScalarVariable name="wear.grid[75]" valueReference="1330" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.013999999999999999"/>
    </ScalarVariable>
    <!-- index 1332 -->
    <ScalarVariable name="wear.grid[76]" valueReference="1331" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.015"/>
    </ScalarVariable>
    <!-- index 1333 -->
    <ScalarVariable name="wear.grid[77]" valueReference="1332" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.016"/>
    </ScalarVariable>
    <!-- index 1334 -->
    <ScalarVariable name="wear.grid[78]" valueReference="1333" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.017"/>
    </ScalarVariable>
    <!-- index 1335 -->
    <ScalarVariable name="wear.grid[79]" valueReference="1334" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.018000000000000002"/>
    </ScalarVariable>
    <!-- index 1336 -->
    <ScalarVariable name="wear.grid[80]" valueReference="1335" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.019000000000000003"/>
    </ScalarVariable>
    <!-- index 1337 -->
    <ScalarVariable name="wear.grid[81]" valueReference="1336" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.020000000000000004"/>
    </ScalarVariable>
    <!-- index 1338 -->
    <ScalarVariable name="wear.grid[82]" valueReference="1337" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.021000000000000005"/>
    </ScalarVariable>
    <!-- index 1339 -->
    <ScalarVariable name="wear.grid[83]" valueReference="1338" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.022000000000000006"/>
    </ScalarVariable>
    <!-- index 1340 -->
    <ScalarVariable name="wear.grid[84]" valueReference="1339" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.023000000000000007"/>
    </ScalarVariable>
    <!-- index 1341 -->
    <ScalarVariable name="wear.grid[85]" valueReference="1340" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.024000000000000007"/>
    </ScalarVariable>
    <!-- index 1342 -->
    <ScalarVariable name="wear.grid[86]" valueReference="1341" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.02500000000000001"/>
    </ScalarVariable>
    <!-- index 1343 -->
    <ScalarVariable name="wear.grid[87]" valueReference="1342" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.02600000000000001"/>
    </ScalarVariable>
    <!-- index 1344 -->
    <ScalarVariable name="wear.grid[88]" valueReference="1343" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.02700000000000001"/>
    </ScalarVariable>
    <!-- index 1345 -->
    <ScalarVariable name="wear.grid[89]" valueReference="1344" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.027999999999999997"/>
    </ScalarVariable>
    <!-- index 1346 -->
    <ScalarVariable name="wear.grid[90]" valueReference="1345" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.028999999999999998"/>
    </ScalarVariable>
    <!-- index 1347 -->
    <ScalarVariable name="wear.grid[91]" valueReference="1346" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.03"/>
    </ScalarVariable>
    <!-- index 1348 -->
    <ScalarVariable name="wear.grid[92]" valueReference="1347" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.031"/>
    </ScalarVariable>
    <!-- index 1349 -->
    <ScalarVariable name="wear.grid[93]" valueReference="1348" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.032"/>
    </ScalarVariable>
    <!-- index 1350 -->
    <ScalarVariable name="wear.grid[94]" valueReference="1349" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.033"/>
    </ScalarVariable>
    <!-- index 1351 -->
    <ScalarVariable name="wear.grid[95]" valueReference="1350" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.034"/>
    </ScalarVariable>
    <!-- index 1352 -->
    <ScalarVariable name="wear.grid[96]" valueReference="1351" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.035"/>
    </ScalarVariable>
    <!-- index 1353 -->
    <ScalarVariable name="wear.grid[97]" valueReference="1352" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.036000000000000004"/>
    </ScalarVariable>
    <!-- index 1354 -->
    <ScalarVariable name="wear.grid[98]" valueReference="1353" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.037000000000000005"/>
    </ScalarVariable>
    <!-- index 1355 -->
    <ScalarVariable name="wear.grid[99]" valueReference="1354" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.038000000000000006"/>
    </ScalarVariable>
    <!-- index 1356 -->
    <ScalarVariable name="wear.grid[100]" valueReference="1355" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.03900000000000001"/>
    </ScalarVariable>
    <!-- index 1357 -->
    <ScalarVariable name="wear.grid[101]" valueReference="1356" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.04000000000000001"/>
    </ScalarVariable>
    <!-- index 1358 -->
    <ScalarVariable name="wear.grid[102]" valueReference="1357" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.04100000000000001"/>
    </ScalarVariable>
    <!-- index 1359 -->
    <ScalarVariable name="wear.grid[103]" valueReference="1358" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.04200000000000001"/>
    </ScalarVariable>
    <!-- index 1360 -->
    <ScalarVariable name="wear.grid[104]" valueReference="1359" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.04300000000000001"/>
    </ScalarVariable>
    <!-- index 1361 -->
    <ScalarVariable name="wear.grid[105]" valueReference="1360" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.04400000000000001"/>
    </ScalarVariable>
    <!-- index 1362 -->
    <ScalarVariable name="wear.grid[106]" valueReference="1361" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.045"/>
    </ScalarVariable>
    <!-- index 1363 -->
    <ScalarVariable name="wear.grid[107]" valueReference="1362" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.046"/>
    </ScalarVariable>
    <!-- index 1364 -->
    <ScalarVariable name="wear.grid[108]" valueReference="1363" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.047"/>
    </ScalarVariable>
    <!-- index 1365 -->
    <ScalarVariable name="wear.grid[109]" valueReference="1364" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.048"/>
    </ScalarVariable>
    <!-- index 1366 -->
    <ScalarVariable name="wear.grid[110]" valueReference="1365" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.049"/>
    </ScalarVariable>
    <!-- index 1367 -->
    <ScalarVariable name="wear.grid[111]" valueReference="1366" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05"/>
    </ScalarVariable>
    <!-- index 1368 -->
    <ScalarVariable name="wear.grid[112]" valueReference="1367" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.051000000000000004"/>
    </ScalarVariable>
    <!-- index 1369 -->
    <ScalarVariable name="wear.grid[113]" valueReference="1368" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.052000000000000005"/>
    </ScalarVariable>
    <!-- index 1370 -->
    <ScalarVariable name="wear.grid[114]" valueReference="1369" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.053000000000000005"/>
    </ScalarVariable>
    <!-- index 1371 -->
    <ScalarVariable name="wear.grid[115]" valueReference="1370" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.054000000000000006"/>
    </ScalarVariable>
    <!-- index 1372 -->
    <ScalarVariable name="wear.grid[116]" valueReference="1371" description="Wheel profile coordinate s_w of wear output grid point k (1 mm spacing)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05500000000000001"/>
    </ScalarVariable>
    <!-- index 1373 -->
    <ScalarVariable name="solver.coupling" valueReference="1372" description="Wheel/rail coupling: 0 explicit (reference), 1 implicit normal contact with the rail compliance of the step" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <!-- index 1374 -->
    <ScalarVariable name="wear.sample_interval" valueReference="1373" description="Interval between wear samples (0 = every internal step); each sample is weighted by the time since the last" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1.0" start="0.005"/>
    </ScalarVariable>
    <!-- index 1375 -->
    <ScalarVariable name="wheelset[1].equivalent_conicity" valueReference="1374" description="Equivalent conicity (EN 15302, 3 mm amplitude) of the current wheel pair on the rails" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1376 -->
    <ScalarVariable name="wheelset[1].left.flange_thickness" valueReference="1375" description="Flange thickness Sd of the current profile (EN 15313: 10 mm above the tread datum, from the flange back)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1377 -->
    <ScalarVariable name="wheelset[1].left.flange_height" valueReference="1376" description="Flange height Sh of the current profile (EN 15313: flange tip above the tread datum)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1378 -->
    <ScalarVariable name="wheelset[1].left.flange_slope" valueReference="1377" description="Flange slope qR of the current profile (EN 15313: from the Sd point to 2 mm below the flange tip)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1379 -->
    <ScalarVariable name="wheelset[1].right.flange_thickness" valueReference="1378" description="Flange thickness Sd of the current profile (EN 15313: 10 mm above the tread datum, from the flange back)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1380 -->
    <ScalarVariable name="wheelset[1].right.flange_height" valueReference="1379" description="Flange height Sh of the current profile (EN 15313: flange tip above the tread datum)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1381 -->
    <ScalarVariable name="wheelset[1].right.flange_slope" valueReference="1380" description="Flange slope qR of the current profile (EN 15313: from the Sd point to 2 mm below the flange tip)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1382 -->
    <ScalarVariable name="wheelset[2].equivalent_conicity" valueReference="1381" description="Equivalent conicity (EN 15302, 3 mm amplitude) of the current wheel pair on the rails" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1383 -->
    <ScalarVariable name="wheelset[2].left.flange_thickness" valueReference="1382" description="Flange thickness Sd of the current profile (EN 15313: 10 mm above the tread datum, from the flange back)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1384 -->
    <ScalarVariable name="wheelset[2].left.flange_height" valueReference="1383" description="Flange height Sh of the current profile (EN 15313: flange tip above the tread datum)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1385 -->
    <ScalarVariable name="wheelset[2].left.flange_slope" valueReference="1384" description="Flange slope qR of the current profile (EN 15313: from the Sd point to 2 mm below the flange tip)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1386 -->
    <ScalarVariable name="wheelset[2].right.flange_thickness" valueReference="1385" description="Flange thickness Sd of the current profile (EN 15313: 10 mm above the tread datum, from the flange back)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1387 -->
    <ScalarVariable name="wheelset[2].right.flange_height" valueReference="1386" description="Flange height Sh of the current profile (EN 15313: flange tip above the tread datum)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1388 -->
    <ScalarVariable name="wheelset[2].right.flange_slope" valueReference="1387" description="Flange slope qR of the current profile (EN 15313: from the Sd point to 2 mm below the flange tip)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1389 -->
    <ScalarVariable name="wheelset[3].equivalent_conicity" valueReference="1388" description="Equivalent conicity (EN 15302, 3 mm amplitude) of the current wheel pair on the rails" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1390 -->
    <ScalarVariable name="wheelset[3].left.flange_thickness" valueReference="1389" description="Flange thickness Sd of the current profile (EN 15313: 10 mm above the tread datum, from the flange back)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1391 -->
    <ScalarVariable name="wheelset[3].left.flange_height" valueReference="1390" description="Flange height Sh of the current profile (EN 15313: flange tip above the tread datum)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1392 -->
    <ScalarVariable name="wheelset[3].left.flange_slope" valueReference="1391" description="Flange slope qR of the current profile (EN 15313: from the Sd point to 2 mm below the flange tip)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1393 -->
    <ScalarVariable name="wheelset[3].right.flange_thickness" valueReference="1392" description="Flange thickness Sd of the current profile (EN 15313: 10 mm above the tread datum, from the flange back)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1394 -->
    <ScalarVariable name="wheelset[3].right.flange_height" valueReference="1393" description="Flange height Sh of the current profile (EN 15313: flange tip above the tread datum)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1395 -->
    <ScalarVariable name="wheelset[3].right.flange_slope" valueReference="1394" description="Flange slope qR of the current profile (EN 15313: from the Sd point to 2 mm below the flange tip)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1396 -->
    <ScalarVariable name="wheelset[4].equivalent_conicity" valueReference="1395" description="Equivalent conicity (EN 15302, 3 mm amplitude) of the current wheel pair on the rails" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1397 -->
    <ScalarVariable name="wheelset[4].left.flange_thickness" valueReference="1396" description="Flange thickness Sd of the current profile (EN 15313: 10 mm above the tread datum, from the flange back)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1398 -->
    <ScalarVariable name="wheelset[4].left.flange_height" valueReference="1397" description="Flange height Sh of the current profile (EN 15313: flange tip above the tread datum)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1399 -->
    <ScalarVariable name="wheelset[4].left.flange_slope" valueReference="1398" description="Flange slope qR of the current profile (EN 15313: from the Sd point to 2 mm below the flange tip)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1400 -->
    <ScalarVariable name="wheelset[4].right.flange_thickness" valueReference="1399" description="Flange thickness Sd of the current profile (EN 15313: 10 mm above the tread datum, from the flange back)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1401 -->
    <ScalarVariable name="wheelset[4].right.flange_height" valueReference="1400" description="Flange height Sh of the current profile (EN 15313: flange tip above the tread datum)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1402 -->
    <ScalarVariable name="wheelset[4].right.flange_slope" valueReference="1401" description="Flange slope qR of the current profile (EN 15313: from the Sd point to 2 mm below the flange tip)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1403 -->
    <ScalarVariable name="contact.normal_law" valueReference="1402" description="Normal-force law: 2 (default) Kik-Piotrowski semi-Hertzian patch of each penetration zone from the gap across it, 0 Zhai&apos;s P = (delta/G)^1.5 with the empirical G(R) on the search&apos;s lobes (the paper), 1 the same with G of the contact&apos;s own Hertz ellipse (local curvatures), 3 the zones of 2 with each strip&apos;s pressure amplitude from the elastic approach at every strip (collocation: the lobe loads of conformal zones, about 1.5 times the cost per simulated second at the same model-chosen step)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="3" start="2"/>
    </ScalarVariable>
    <!-- index 1404 -->
    <ScalarVariable name="track.k_pr" valueReference="1403" description="Fastener roll stiffness per rail seat (rail roll relative to the sleeper); default = K_pv b_f^2/12 of the Table 2 pad (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0.0" max="1000000000.0" start="121875.0"/>
    </ScalarVariable>
    <!-- index 1405 -->
    <ScalarVariable name="track.c_pr" valueReference="1404" description="Fastener roll damping per rail seat; default = C_pv b_f^2/12 of the Table 2 pad (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="10000000.0" start="140.625"/>
    </ScalarVariable>
    <!-- index 1406 -->
    <ScalarVariable name="wheelset[1].left.rail_elastic_y" valueReference="1405" description="Elastic lateral rail displacement at the contact (track motion, + left; 0 on rigid track)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1407 -->
    <ScalarVariable name="wheelset[1].left.rail_elastic_z" valueReference="1406" description="Elastic vertical rail displacement at the contact (track motion, + up; 0 on rigid track)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1408 -->
    <ScalarVariable name="wheelset[1].left.rail_elastic_roll" valueReference="1407" description="Elastic rail roll at the contact (0 on rigid track)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="mrad"/>
    </ScalarVariable>
    <!-- index 1409 -->
    <ScalarVariable name="wheelset[1].left.irregularity_y" valueReference="1408" description="Track irregularity at the contact: lateral shift of this rail (alignment, + left; faded in over the first metres)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1410 -->
    <ScalarVariable name="wheelset[1].left.irregularity_z" valueReference="1409" description="Track irregularity at the contact: vertical shift of this rail (level, + up; faded in over the first metres)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1411 -->
    <ScalarVariable name="wheelset[1].right.rail_elastic_y" valueReference="1410" description="Elastic lateral rail displacement at the contact (track motion, + left; 0 on rigid track)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1412 -->
    <ScalarVariable name="wheelset[1].right.rail_elastic_z" valueReference="1411" description="Elastic vertical rail displacement at the contact (track motion, + up; 0 on rigid track)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1413 -->
    <ScalarVariable name="wheelset[1].right.rail_elastic_roll" valueReference="1412" description="Elastic rail roll at the contact (0 on rigid track)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="mrad"/>
    </ScalarVariable>
    <!-- index 1414 -->
    <ScalarVariable name="wheelset[1].right.irregularity_y" valueReference="1413" description="Track irregularity at the contact: lateral shift of this rail (alignment, + left; faded in over the first metres)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1415 -->
    <ScalarVariable name="wheelset[1].right.irregularity_z" valueReference="1414" description="Track irregularity at the contact: vertical shift of this rail (level, + up; faded in over the first metres)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1416 -->
    <ScalarVariable name="wheelset[2].left.rail_elastic_y" valueReference="1415" description="Elastic lateral rail displacement at the contact (track motion, + left; 0 on rigid track)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1417 -->
    <ScalarVariable name="wheelset[2].left.rail_elastic_z" valueReference="1416" description="Elastic vertical rail displacement at the contact (track motion, + up; 0 on rigid track)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1418 -->
    <ScalarVariable name="wheelset[2].left.rail_elastic_roll" valueReference="1417" description="Elastic rail roll at the contact (0 on rigid track)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="mrad"/>
    </ScalarVariable>
    <!-- index 1419 -->
    <ScalarVariable name="wheelset[2].left.irregularity_y" valueReference="1418" description="Track irregularity at the contact: lateral shift of this rail (alignment, + left; faded in over the first metres)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1420 -->
    <ScalarVariable name="wheelset[2].left.irregularity_z" valueReference="1419" description="Track irregularity at the contact: vertical shift of this rail (level, + up; faded in over the first metres)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1421 -->
    <ScalarVariable name="wheelset[2].right.rail_elastic_y" valueReference="1420" description="Elastic lateral rail displacement at the contact (track motion, + left; 0 on rigid track)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1422 -->
    <ScalarVariable name="wheelset[2].right.rail_elastic_z" valueReference="1421" description="Elastic vertical rail displacement at the contact (track motion, + up; 0 on rigid track)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1423 -->
    <ScalarVariable name="wheelset[2].right.rail_elastic_roll" valueReference="1422" description="Elastic rail roll at the contact (0 on rigid track)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="mrad"/>
    </ScalarVariable>
    <!-- index 1424 -->
    <ScalarVariable name="wheelset[2].right.irregularity_y" valueReference="1423" description="Track irregularity at the contact: lateral shift of this rail (alignment, + left; faded in over the first metres)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1425 -->
    <ScalarVariable name="wheelset[2].right.irregularity_z" valueReference="1424" description="Track irregularity at the contact: vertical shift of this rail (level, + up; faded in over the first metres)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1426 -->
    <ScalarVariable name="wheelset[3].left.rail_elastic_y" valueReference="1425" description="Elastic lateral rail displacement at the contact (track motion, + left; 0 on rigid track)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1427 -->
    <ScalarVariable name="wheelset[3].left.rail_elastic_z" valueReference="1426" description="Elastic vertical rail displacement at the contact (track motion, + up; 0 on rigid track)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1428 -->
    <ScalarVariable name="wheelset[3].left.rail_elastic_roll" valueReference="1427" description="Elastic rail roll at the contact (0 on rigid track)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="mrad"/>
    </ScalarVariable>
    <!-- index 1429 -->
    <ScalarVariable name="wheelset[3].left.irregularity_y" valueReference="1428" description="Track irregularity at the contact: lateral shift of this rail (alignment, + left; faded in over the first metres)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1430 -->
    <ScalarVariable name="wheelset[3].left.irregularity_z" valueReference="1429" description="Track irregularity at the contact: vertical shift of this rail (level, + up; faded in over the first metres)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1431 -->
    <ScalarVariable name="wheelset[3].right.rail_elastic_y" valueReference="1430" description="Elastic lateral rail displacement at the contact (track motion, + left; 0 on rigid track)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1432 -->
    <ScalarVariable name="wheelset[3].right.rail_elastic_z" valueReference="1431" description="Elastic vertical rail displacement at the contact (track motion, + up; 0 on rigid track)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1433 -->
    <ScalarVariable name="wheelset[3].right.rail_elastic_roll" valueReference="1432" description="Elastic rail roll at the contact (0 on rigid track)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="mrad"/>
    </ScalarVariable>
    <!-- index 1434 -->
    <ScalarVariable name="wheelset[3].right.irregularity_y" valueReference="1433" description="Track irregularity at the contact: lateral shift of this rail (alignment, + left; faded in over the first metres)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1435 -->
    <ScalarVariable name="wheelset[3].right.irregularity_z" valueReference="1434" description="Track irregularity at the contact: vertical shift of this rail (level, + up; faded in over the first metres)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1436 -->
    <ScalarVariable name="wheelset[4].left.rail_elastic_y" valueReference="1435" description="Elastic lateral rail displacement at the contact (track motion, + left; 0 on rigid track)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1437 -->
    <ScalarVariable name="wheelset[4].left.rail_elastic_z" valueReference="1436" description="Elastic vertical rail displacement at the contact (track motion, + up; 0 on rigid track)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1438 -->
    <ScalarVariable name="wheelset[4].left.rail_elastic_roll" valueReference="1437" description="Elastic rail roll at the contact (0 on rigid track)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="mrad"/>
    </ScalarVariable>
    <!-- index 1439 -->
    <ScalarVariable name="wheelset[4].left.irregularity_y" valueReference="1438" description="Track irregularity at the contact: lateral shift of this rail (alignment, + left; faded in over the first metres)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1440 -->
    <ScalarVariable name="wheelset[4].left.irregularity_z" valueReference="1439" description="Track irregularity at the contact: vertical shift of this rail (level, + up; faded in over the first metres)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1441 -->
    <ScalarVariable name="wheelset[4].right.rail_elastic_y" valueReference="1440" description="Elastic lateral rail displacement at the contact (track motion, + left; 0 on rigid track)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1442 -->
    <ScalarVariable name="wheelset[4].right.rail_elastic_z" valueReference="1441" description="Elastic vertical rail displacement at the contact (track motion, + up; 0 on rigid track)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1443 -->
    <ScalarVariable name="wheelset[4].right.rail_elastic_roll" valueReference="1442" description="Elastic rail roll at the contact (0 on rigid track)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="mrad"/>
    </ScalarVariable>
    <!-- index 1444 -->
    <ScalarVariable name="wheelset[4].right.irregularity_y" valueReference="1443" description="Track irregularity at the contact: lateral shift of this rail (alignment, + left; faded in over the first metres)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1445 -->
    <ScalarVariable name="wheelset[4].right.irregularity_z" valueReference="1444" description="Track irregularity at the contact: vertical shift of this rail (level, + up; faded in over the first metres)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 1446 -->
    <ScalarVariable name="solver.search_interval" valueReference="1445" description="Implicit coupling: a full contact search of each wheel at least every N internal steps (0, the default: the model chooses, 4 on flexible track with the Kik-Piotrowski zones of either kind, 2 on rigid track with contact.normal_law 2, else 1 = every step; the explicit coupling always searches every step); in between, with the zones, the gap is evaluated only at the last full search&apos;s minima and cols, unless the wheel has moved enough relative to the rail for a new minimum to penetrate (the wheels&apos; full searches staggered over the steps)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="8" start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="144" dependencies="" dependenciesKind=""/>
      <Unknown index="145" dependencies="" dependenciesKind=""/>
      <Unknown index="146" dependencies="" dependenciesKind=""/>
      <Unknown index="147" dependencies="" dependenciesKind=""/>
      <Unknown index="148" dependencies="" dependenciesKind=""/>
      <Unknown index="149" dependencies="" dependenciesKind=""/>
      <Unknown index="150" dependencies="" dependenciesKind=""/>
      <Unknown index="151" dependencies="" dependenciesKind=""/>
      <Unknown index="152" dependencies="" dependenciesKind=""/>
      <Unknown index="153" dependencies="" dependenciesKind=""/>
      <Unknown index="154" dependencies="" dependenciesKind=""/>
      <Unknown index="155" dependencies="" dependenciesKind=""/>
      <Unknown index="156" dependencies="" dependenciesKind=""/>
      <Unknown index="157" dependencies="" dependenciesKind=""/>
      <Unknown index="158" dependencies="" dependenciesKind=""/>
      <Unknown index="159" dependencies="" dependenciesKind=""/>
      <Unknown index="160" dependencies="" dependenciesKind=""/>
      <Unknown index="161" dependencies="" dependenciesKind=""/>
      <Unknown index="162" dependencies="" dependenciesKind=""/>
      <Unknown index="163" dependencies="" dependenciesKind=""/>
      <Unknown index="164" dependencies="" dependenciesKind=""/>
      <Unknown index="165" dependencies="" dependenciesKind=""/>
      <Unknown index="166" dependencies="" dependenciesKind=""/>
      <Unknown index="167" dependencies="" dependenciesKind=""/>
      <Unknown index="168" dependencies="" dependenciesKind=""/>
      <Unknown index="169" dependencies="" dependenciesKind=""/>
      <Unknown index="170" dependencies="" dependenciesKind=""/>
      <Unknown index="171" dependencies="" dependenciesKind=""/>
      <Unknown index="172" dependencies="" dependenciesKind=""/>
      <Unknown index="173" dependencies="" dependenciesKind=""/>
      <Unknown index="174" dependencies="" dependenciesKind=""/>
      <Unknown index="175" dependencies="" dependenciesKind=""/>
      <Unknown index="176" dependencies="" dependenciesKind=""/>
      <Unknown index="177" dependencies="" dependenciesKind=""/>
      <Unknown index="178" dependencies="" dependenciesKind=""/>
      <Unknown index="179" dependencies="" dependenciesKind=""/>
      <Unknown index="180" dependencies="" dependenciesKind=""/>
      <Unknown index="181" dependencies="" dependenciesKind=""/>
      <Unknown index="182" dependencies="" dependenciesKind=""/>
      <Unknown index="183" dependencies="" dependenciesKind=""/>
      <Unknown index="184" dependencies="" dependenciesKind=""/>
      <Unknown index="185" dependencies="" dependenciesKind=""/>
      <Unknown index="186" dependencies="" dependenciesKind=""/>
      <Unknown index="187" dependencies="" dependenciesKind=""/>
      <Unknown index="188" dependencies="" dependenciesKind=""/>
      <Unknown index="189" dependencies="" dependenciesKind=""/>
      <Unknown index="190" dependencies="" dependenciesKind=""/>
      <Unknown index="191" dependencies="" dependenciesKind=""/>
      <Unknown index="192" dependencies="" dependenciesKind=""/>
      <Unknown index="193" dependencies="" dependenciesKind=""/>
      <Unknown index="194" dependencies="" dependenciesKind=""/>
      <Unknown index="195" dependencies="" dependenciesKind=""/>
      <Unknown index="196" dependencies="" dependenciesKind=""/>
      <Unknown index="197" dependencies="" dependenciesKind=""/>
      <Unknown index="198" dependencies="" dependenciesKind=""/>
      <Unknown index="199" dependencies="" dependenciesKind=""/>
      <Unknown index="200" dependencies="" dependenciesKind=""/>
      <Unknown index="201" dependencies="" dependenciesKind=""/>
      <Unknown index="202" dependencies="" dependenciesKind=""/>
      <Unknown index="203" dependencies="" dependenciesKind=""/>
      <Unknown index="204" dependencies="" dependenciesKind=""/>
      <Unknown index="205" dependencies="" dependenciesKind=""/>
      <Unknown index="206" dependencies="" dependenciesKind=""/>
      <Unknown index="207" dependencies="" dependenciesKind=""/>
      <Unknown index="208" dependencies="" dependenciesKind=""/>
      <Unknown index="209" dependencies="" dependenciesKind=""/>
      <Unknown index="210" dependencies="" dependenciesKind=""/>
      <Unknown index="211" dependencies="" dependenciesKind=""/>
      <Unknown index="212" dependencies="" dependenciesKind=""/>
      <Unknown index="213" dependencies="" dependenciesKind=""/>
      <Unknown index="214" dependencies="" dependenciesKind=""/>
      <Unknown index="215" dependencies="" dependenciesKind=""/>
      <Unknown index="216" dependencies="" dependenciesKind=""/>
      <Unknown index="217" dependencies="" dependenciesKind=""/>
      <Unknown index="218" dependencies="" dependenciesKind=""/>
      <Unknown index="219" dependencies="" dependenciesKind=""/>
      <Unknown index="220" dependencies="" dependenciesKind=""/>
      <Unknown index="221" dependencies="" dependenciesKind=""/>
      <Unknown index="222" dependencies="" dependenciesKind=""/>
      <Unknown index="223" dependencies="" dependenciesKind=""/>
      <Unknown index="224" dependencies="" dependenciesKind=""/>
      <Unknown index="225" dependencies="" dependenciesKind=""/>
      <Unknown index="226" dependencies="" dependenciesKind=""/>
      <Unknown index="227" dependencies="" dependenciesKind=""/>
      <Unknown index="228" dependencies="" dependenciesKind=""/>
      <Unknown index="229" dependencies="" dependenciesKind=""/>
      <Unknown index="230" dependencies="" dependenciesKind=""/>
      <Unknown index="231" dependencies="" dependenciesKind=""/>
      <Unknown index="232" dependencies="" dependenciesKind=""/>
      <Unknown index="233" dependencies="" dependenciesKind=""/>
      <Unknown index="234" dependencies="" dependenciesKind=""/>
      <Unknown index="235" dependencies="" dependenciesKind=""/>
      <Unknown index="236" dependencies="" dependenciesKind=""/>
      <Unknown index="237" dependencies="" dependenciesKind=""/>
      <Unknown index="238" dependencies="" dependenciesKind=""/>
      <Unknown index="239" dependencies="" dependenciesKind=""/>
      <Unknown index="240" dependencies="" dependenciesKind=""/>
      <Unknown index="241" dependencies="" dependenciesKind=""/>
      <Unknown index="242" dependencies="" dependenciesKind=""/>
      <Unknown index="243" dependencies="" dependenciesKind=""/>
      <Unknown index="244" dependencies="" dependenciesKind=""/>
      <Unknown index="245" dependencies="" dependenciesKind=""/>
      <Unknown index="246" dependencies="" dependenciesKind=""/>
      <Unknown index="247" dependencies="" dependenciesKind=""/>
      <Unknown index="248" dependencies="" dependenciesKind=""/>
      <Unknown index="249" dependencies="" dependenciesKind=""/>
      <Unknown index="250" dependencies="" dependenciesKind=""/>
      <Unknown index="251" dependencies="" dependenciesKind=""/>
      <Unknown index="252" dependencies="" dependenciesKind=""/>
      <Unknown index="253" dependencies="" dependenciesKind=""/>
      <Unknown index="254" dependencies="" dependenciesKind=""/>
      <Unknown index="255" dependencies="" dependenciesKind=""/>
      <Unknown index="256" dependencies="" dependenciesKind=""/>
      <Unknown index="257" dependencies="" dependenciesKind=""/>
      <Unknown index="258" dependencies="" dependenciesKind=""/>
      <Unknown index="259" dependencies="" dependenciesKind=""/>
      <Unknown index="260" dependencies="" dependenciesKind=""/>
      <Unknown index="261" dependencies="" dependenciesKind=""/>
      <Unknown index="262" dependencies="" dependenciesKind=""/>
      <Unknown index="263" dependencies="" dependenciesKind=""/>
      <Unknown index="264" dependencies="" dependenciesKind=""/>
      <Unknown index="265" dependencies="" dependenciesKind=""/>
      <Unknown index="266" dependencies="" dependenciesKind=""/>
      <Unknown index="267" dependencies="" dependenciesKind=""/>
      <Unknown index="268" dependencies="" dependenciesKind=""/>
      <Unknown index="269" dependencies="" dependenciesKind=""/>
      <Unknown index="270" dependencies="" dependenciesKind=""/>
      <Unknown index="271" dependencies="" dependenciesKind=""/>
      <Unknown index="272" dependencies="" dependenciesKind=""/>
      <Unknown index="273" dependencies="" dependenciesKind=""/>
      <Unknown index="274" dependencies="" dependenciesKind=""/>
      <Unknown index="275" dependencies="" dependenciesKind=""/>
      <Unknown index="276" dependencies="" dependenciesKind=""/>
      <Unknown index="277" dependencies="" dependenciesKind=""/>
      <Unknown index="278" dependencies="" dependenciesKind=""/>
      <Unknown index="279" dependencies="" dependenciesKind=""/>
      <Unknown index="280" dependencies="" dependenciesKind=""/>
      <Unknown index="281" dependencies="" dependenciesKind=""/>
      <Unknown index="282" dependencies="" dependenciesKind=""/>
      <Unknown index="283" dependencies="" dependenciesKind=""/>
      <Unknown index="284" dependencies="" dependenciesKind=""/>
      <Unknown index="285" dependencies="" dependenciesKind=""/>
      <Unknown index="286" dependencies="" dependenciesKind=""/>
      <Unknown index="287" dependencies="" dependenciesKind=""/>
      <Unknown index="288" dependencies="" dependenciesKind=""/>
      <Unknown index="289" dependencies="" dependenciesKind=""/>
      <Unknown index="290" dependencies="" dependenciesKind=""/>
      <Unknown index="291" dependencies="" dependenciesKind=""/>
      <Unknown index="292" dependencies="" dependenciesKind=""/>
      <Unknown index="293" dependencies="" dependenciesKind=""/>
      <Unknown index="294" dependencies="" dependenciesKind=""/>
      <Unknown index="295" dependencies="" dependenciesKind=""/>
      <Unknown index="296" dependencies="" dependenciesKind=""/>
      <Unknown index="297" dependencies="" dependenciesKind=""/>
      <Unknown index="298" dependencies="" dependenciesKind=""/>
      <Unknown index="299" dependencies="" dependenciesKind=""/>
      <Unknown index="300" dependencies="" dependenciesKind=""/>
      <Unknown index="301" dependencies="" dependenciesKind=""/>
      <Unknown index="302" dependencies="" dependenciesKind=""/>
      <Unknown index="303" dependencies="" dependenciesKind=""/>
      <Unknown index="304" dependencies="" dependenciesKind=""/>
      <Unknown index="305" dependencies="" dependenciesKind=""/>
      <Unknown index="306" dependencies="" dependenciesKind=""/>
      <Unknown index="307" dependencies="" dependenciesKind=""/>
      <Unknown index="308" dependencies="" dependenciesKind=""/>
      <Unknown index="309" dependencies="" dependenciesKind=""/>
      <Unknown index="310" dependencies="" dependenciesKind=""/>
      <Unknown index="311" dependencies="" dependenciesKind=""/>
      <Unknown index="312" dependencies="" dependenciesKind=""/>
      <Unknown index="313" dependencies="" dependenciesKind=""/>
      <Unknown index="314" dependencies="" dependenciesKind=""/>
      <Unknown index="315" dependencies="" dependenciesKind=""/>
      <Unknown index="316" dependencies="" dependenciesKind=""/>
      <Unknown index="317" dependencies="" dependenciesKind=""/>
      <Unknown index="318" dependencies="" dependenciesKind=""/>
      <Unknown index="319" dependencies="" dependenciesKind=""/>
      <Unknown index="320" dependencies="" dependenciesKind=""/>
      <Unknown index="321" dependencies="" dependenciesKind=""/>
      <Unknown index="322" dependencies="" dependenciesKind=""/>
      <Unknown index="323" dependencies="" dependenciesKind=""/>
      <Unknown index="324" dependencies="" dependenciesKind=""/>
      <Unknown index="325" dependencies="" dependenciesKind=""/>
      <Unknown index="326" dependencies="" dependenciesKind=""/>
      <Unknown index="327" dependencies="" dependenciesKind=""/>
      <Unknown index="328" dependencies="" dependenciesKind=""/>
      <Unknown index="329" dependencies="" dependenciesKind=""/>
      <Unknown index="330" dependencies="" dependenciesKind=""/>
      <Unknown index="331" dependencies="" dependenciesKind=""/>
      <Unknown index="332" dependencies="" dependenciesKind=""/>
      <Unknown index="333" dependencies="" dependenciesKind=""/>
      <Unknown index="334" dependencies="" dependenciesKind=""/>
      <Unknown index="335" dependencies="" dependenciesKind=""/>
      <Unknown index="336" dependencies="" dependenciesKind=""/>
      <Unknown index="337" dependencies="" dependenciesKind=""/>
      <Unknown index="338" dependencies="" dependenciesKind=""/>
      <Unknown index="339" dependencies="" dependenciesKind=""/>
      <Unknown index="340" dependencies="" dependenciesKind=""/>
      <Unknown index="341" dependencies="" dependenciesKind=""/>
      <Unknown index="342" dependencies="" dependenciesKind=""/>
      <Unknown index="343" dependencies="" dependenciesKind=""/>
      <Unknown index="344" dependencies="" dependenciesKind=""/>
      <Unknown index="345" dependencies="" dependenciesKind=""/>
      <Unknown index="346" dependencies="" dependenciesKind=""/>
      <Unknown index="347" dependencies="" dependenciesKind=""/>
      <Unknown index="348" dependencies="" dependenciesKind=""/>
      <Unknown index="349" dependencies="" dependenciesKind=""/>
      <Unknown index="350" dependencies="" dependenciesKind=""/>
      <Unknown index="351" dependencies="" dependenciesKind=""/>
      <Unknown index="352" dependencies="" dependenciesKind=""/>
      <Unknown index="353" dependencies="" dependenciesKind=""/>
      <Unknown index="354" dependencies="" dependenciesKind=""/>
      <Unknown index="355" dependencies="" dependenciesKind=""/>
      <Unknown index="356" dependencies="" dependenciesKind=""/>
      <Unknown index="357" dependencies="" dependenciesKind=""/>
      <Unknown index="358" dependencies="" dependenciesKind=""/>
      <Unknown index="359" dependencies="" dependenciesKind=""/>
      <Unknown index="360" dependencies="" dependenciesKind=""/>
      <Unknown index="361" dependencies="" dependenciesKind=""/>
      <Unknown index="362" dependencies="" dependenciesKind=""/>
      <Unknown index="363" dependencies="" dependenciesKind=""/>
      <Unknown index="364" dependencies="" dependenciesKind=""/>
      <Unknown index="365" dependencies="" dependenciesKind=""/>
      <Unknown index="366" dependencies="" dependenciesKind=""/>
      <Unknown index="367" dependencies="" dependenciesKind=""/>
      <Unknown index="368" dependencies="" dependenciesKind=""/>
      <Unknown index="369" dependencies="" dependenciesKind=""/>
      <Unknown index="370" dependencies="" dependenciesKind=""/>
      <Unknown index="371" dependencies="" dependenciesKind=""/>
      <Unknown index="372" dependencies="" dependenciesKind=""/>
      <Unknown index="373" dependencies="" dependenciesKind=""/>
      <Unknown index="374" dependencies="" dependenciesKind=""/>
      <Unknown index="375" dependencies="" dependenciesKind=""/>
      <Unknown index="376" dependencies="" dependenciesKind=""/>
      <Unknown index="377" dependencies="" dependenciesKind=""/>
      <Unknown index="378" dependencies="" dependenciesKind=""/>
      <Unknown index="379" dependencies="" dependenciesKind=""/>
      <Unknown index="380" dependencies="" dependenciesKind=""/>
      <Unknown index="381" dependencies="" dependenciesKind=""/>
      <Unknown index="382" dependencies="" dependenciesKind=""/>
      <Unknown index="383" dependencies="" dependenciesKind=""/>
      <Unknown index="384" dependencies="" dependenciesKind=""/>
      <Unknown index="385" dependencies="" dependenciesKind=""/>
      <Unknown index="386" dependencies="" dependenciesKind=""/>
      <Unknown index="387" dependencies="" dependenciesKind=""/>
      <Unknown index="388" dependencies="" dependenciesKind=""/>
      <Unknown index="389" dependencies="" dependenciesKind=""/>
      <Unknown index="390" dependencies="" dependenciesKind=""/>
      <Unknown index="391" dependencies="" dependenciesKind=""/>
      <Unknown index="392" dependencies="" dependenciesKind=""/>
      <Unknown index="393" dependencies="" dependenciesKind=""/>
      <Unknown index="394" dependencies="" dependenciesKind=""/>
      <Unknown index="395" dependencies="" dependenciesKind=""/>
      <Unknown index="396" dependencies="" dependenciesKind=""/>
      <Unknown index="397" dependencies="" dependenciesKind=""/>
      <Unknown index="398" dependencies="" dependenciesKind=""/>
      <Unknown index="399" dependencies="" dependenciesKind=""/>
      <Unknown index="400" dependencies="" dependenciesKind=""/>
      <Unknown index="401" dependencies="" dependenciesKind=""/>
      <Unknown index="402" dependencies="" dependenciesKind=""/>
      <Unknown index="403" dependencies="" dependenciesKind=""/>
      <Unknown index="404" dependencies="" dependenciesKind=""/>
      <Unknown index="405" dependencies="" dependenciesKind=""/>
      <Unknown index="406" dependencies="" dependenciesKind=""/>
      <Unknown index="407" dependencies="" dependenciesKind=""/>
      <Unknown index="408" dependencies="" dependenciesKind=""/>
      <Unknown index="409" dependencies="" dependenciesKind=""/>
      <Unknown index="410" dependencies="" dependenciesKind=""/>
      <Unknown index="411" dependencies="" dependenciesKind=""/>
      <Unknown index="412" dependencies="" dependenciesKind=""/>
      <Unknown index="413" dependencies="" dependenciesKind=""/>
      <Unknown index="414" dependencies="" dependenciesKind=""/>
      <Unknown index="415" dependencies="" dependenciesKind=""/>
      <Unknown index="416" dependencies="" dependenciesKind=""/>
      <Unknown index="417" dependencies="" dependenciesKind=""/>
      <Unknown index="418" dependencies="" dependenciesKind=""/>
      <Unknown index="419" dependencies="" dependenciesKind=""/>
      <Unknown index="420" dependencies="" dependenciesKind=""/>
      <Unknown index="421" dependencies="" dependenciesKind=""/>
      <Unknown index="422" dependencies="" dependenciesKind=""/>
      <Unknown index="423" dependencies="" dependenciesKind=""/>
      <Unknown index="424" dependencies="" dependenciesKind=""/>
      <Unknown index="425" dependencies="" dependenciesKind=""/>
      <Unknown index="426" dependencies="" dependenciesKind=""/>
      <Unknown index="427" dependencies="" dependenciesKind=""/>
      <Unknown index="428" dependencies="" dependenciesKind=""/>
      <Unknown index="429" dependencies="" dependenciesKind=""/>
      <Unknown index="430" dependencies="" dependenciesKind=""/>
      <Unknown index="431" dependencies="" dependenciesKind=""/>
      <Unknown index="432" dependencies="" dependenciesKind=""/>
      <Unknown index="433" dependencies="" dependenciesKind=""/>
      <Unknown index="434" dependencies="" dependenciesKind=""/>
      <Unknown index="435" dependencies="" dependenciesKind=""/>
      <Unknown index="436" dependencies="" dependenciesKind=""/>
      <Unknown index="437" dependencies="" dependenciesKind=""/>
      <Unknown index="438" dependencies="" dependenciesKind=""/>
      <Unknown index="439" dependencies="" dependenciesKind=""/>
      <Unknown index="440" dependencies="" dependenciesKind=""/>
      <Unknown index="441" dependencies="" dependenciesKind=""/>
      <Unknown index="442" dependencies="" dependenciesKind=""/>
      <Unknown index="443" dependencies="" dependenciesKind=""/>
      <Unknown index="444" dependencies="" dependenciesKind=""/>
      <Unknown index="445" dependencies="" dependenciesKind=""/>
      <Unknown index="446" dependencies="" dependenciesKind=""/>
      <Unknown index="447" dependencies="" dependenciesKind=""/>
      <Unknown index="448" dependencies="" dependenciesKind=""/>
      <Unknown index="449" dependencies="" dependenciesKind=""/>
      <Unknown index="450" dependencies="" dependenciesKind=""/>
      <Unknown index="451" dependencies="" dependenciesKind=""/>
      <Unknown index="452" dependencies="" dependenciesKind=""/>
      <Unknown index="453" dependencies="" dependenciesKind=""/>
      <Unknown index="454" dependencies="" dependenciesKind=""/>
      <Unknown index="455" dependencies="" dependenciesKind=""/>
      <Unknown index="456" dependencies="" dependenciesKind=""/>
      <Unknown index="457" dependencies="" dependenciesKind=""/>
      <Unknown index="458" dependencies="" dependenciesKind=""/>
      <Unknown index="459" dependencies="" dependenciesKind=""/>
      <Unknown index="460" dependencies="" dependenciesKind=""/>
      <Unknown index="461" dependencies="" dependenciesKind=""/>
      <Unknown index="462" dependencies="" dependenciesKind=""/>
      <Unknown index="463" dependencies="" dependenciesKind=""/>
      <Unknown index="464" dependencies="" dependenciesKind=""/>
      <Unknown index="465" dependencies="" dependenciesKind=""/>
      <Unknown index="466" dependencies="" dependenciesKind=""/>
      <Unknown index="467" dependencies="" dependenciesKind=""/>
      <Unknown index="468" dependencies="" dependenciesKind=""/>
      <Unknown index="469" dependencies="" dependenciesKind=""/>
      <Unknown index="470" dependencies="" dependenciesKind=""/>
      <Unknown index="471" dependencies="" dependenciesKind=""/>
      <Unknown index="472" dependencies="" dependenciesKind=""/>
      <Unknown index="473" dependencies="" dependenciesKind=""/>
      <Unknown index="474" dependencies="" dependenciesKind=""/>
      <Unknown index="475" dependencies="" dependenciesKind=""/>
      <Unknown index="476" dependencies="" dependenciesKind=""/>
      <Unknown index="477" dependencies="" dependenciesKind=""/>
      <Unknown index="478" dependencies="" dependenciesKind=""/>
      <Unknown index="479" dependencies="" dependenciesKind=""/>
      <Unknown index="480" dependencies="" dependenciesKind=""/>
      <Unknown index="481" dependencies="" dependenciesKind=""/>
      <Unknown index="482" dependencies="" dependenciesKind=""/>
      <Unknown index="483" dependencies="" dependenciesKind=""/>
      <Unknown index="484" dependencies="" dependenciesKind=""/>
      <Unknown index="485" dependencies="" dependenciesKind=""/>
      <Unknown index="486" dependencies="" dependenciesKind=""/>
      <Unknown index="487" dependencies="" dependenciesKind=""/>
      <Unknown index="488" dependencies="" dependenciesKind=""/>
      <Unknown index="489" dependencies="" dependenciesKind=""/>
      <Unknown index="490" dependencies="" dependenciesKind=""/>
      <Unknown index="491" dependencies="" dependenciesKind=""/>
      <Unknown index="492" dependencies="" dependenciesKind=""/>
      <Unknown index="493" dependencies="" dependenciesKind=""/>
      <Unknown index="494" dependencies="" dependenciesKind=""/>
      <Unknown index="495" dependencies="" dependenciesKind=""/>
      <Unknown index="496" dependencies="" dependenciesKind=""/>
      <Unknown index="497" dependencies="" dependenciesKind=""/>
      <Unknown index="498" dependencies="" dependenciesKind=""/>
      <Unknown index="499" dependencies="" dependenciesKind=""/>
      <Unknown index="500" dependencies="" dependenciesKind=""/>
      <Unknown index="501" dependencies="" dependenciesKind=""/>
      <Unknown index="502" dependencies="" dependenciesKind=""/>
      <Unknown index="503" dependencies="" dependenciesKind=""/>
      <Unknown index="504" dependencies="" dependenciesKind=""/>
      <Unknown index="505" dependencies="" dependenciesKind=""/>
      <Unknown index="506" dependencies="" dependenciesKind=""/>
      <Unknown index="507" dependencies="" dependenciesKind=""/>
      <Unknown index="508" dependencies="" dependenciesKind=""/>
      <Unknown index="509" dependencies="" dependenciesKind=""/>
      <Unknown index="510" dependencies="" dependenciesKind=""/>
      <Unknown index="511" dependencies="" dependenciesKind=""/>
      <Unknown index="512" dependencies="" dependenciesKind=""/>
      <Unknown index="513" dependencies="" dependenciesKind=""/>
      <Unknown index="514" dependencies="" dependenciesKind=""/>
      <Unknown index="515" dependencies="" dependenciesKind=""/>
      <Unknown index="516" dependencies="" dependenciesKind=""/>
      <Unknown index="517" dependencies="" dependenciesKind=""/>
      <Unknown index="518" dependencies="" dependenciesKind=""/>
      <Unknown index="519" dependencies="" dependenciesKind=""/>
      <Unknown index="520" dependencies="" dependenciesKind=""/>
      <Unknown index="521" dependencies="" dependenciesKind=""/>
      <Unknown index="522" dependencies="" dependenciesKind=""/>
      <Unknown index="523" dependencies="" dependenciesKind=""/>
      <Unknown index="524" dependencies="" dependenciesKind=""/>
      <Unknown index="525" dependencies="" dependenciesKind=""/>
      <Unknown index="526" dependencies="" dependenciesKind=""/>
      <Unknown index="527" dependencies="" dependenciesKind=""/>
      <Unknown index="528" dependencies="" dependenciesKind=""/>
      <Unknown index="529" dependencies="" dependenciesKind=""/>
      <Unknown index="530" dependencies="" dependenciesKind=""/>
      <Unknown index="531" dependencies="" dependenciesKind=""/>
      <Unknown index="532" dependencies="" dependenciesKind=""/>
      <Unknown index="533" dependencies="" dependenciesKind=""/>
      <Unknown index="534" dependencies="" dependenciesKind=""/>
      <Unknown index="535" dependencies="" dependenciesKind=""/>
      <Unknown index="536" dependencies="" dependenciesKind=""/>
      <Unknown index="537" dependencies="" dependenciesKind=""/>
      <Unknown index="538" dependencies="" dependenciesKind=""/>
      <Unknown index="539" dependencies="" dependenciesKind=""/>
      <Unknown index="540" dependencies="" dependenciesKind=""/>
      <Unknown index="541" dependencies="" dependenciesKind=""/>
      <Unknown index="542" dependencies="" dependenciesKind=""/>
      <Unknown index="543" dependencies="" dependenciesKind=""/>
      <Unknown index="544" dependencies="" dependenciesKind=""/>
      <Unknown index="545" dependencies="" dependenciesKind=""/>
      <Unknown index="546" dependencies="" dependenciesKind=""/>
      <Unknown index="547" dependencies="" dependenciesKind=""/>
      <Unknown index="548" dependencies="" dependenciesKind=""/>
      <Unknown index="549" dependencies="" dependenciesKind=""/>
      <Unknown index="550" dependencies="" dependenciesKind=""/>
      <Unknown index="551" dependencies="" dependenciesKind=""/>
      <Unknown index="552" dependencies="" dependenciesKind=""/>
      <Unknown index="553" dependencies="" dependenciesKind=""/>
      <Unknown index="554" dependencies="" dependenciesKind=""/>
      <Unknown index="555" dependencies="" dependenciesKind=""/>
      <Unknown index="556" dependencies="" dependenciesKind=""/>
      <Unknown index="557" dependencies="" dependenciesKind=""/>
      <Unknown index="558" dependencies="" dependenciesKind=""/>
      <Unknown index="559" dependencies="" dependenciesKind=""/>
      <Unknown index="560" dependencies="" dependenciesKind=""/>
      <Unknown index="561" dependencies="" dependenciesKind=""/>
      <Unknown index="562" dependencies="" dependenciesKind=""/>
      <Unknown index="563" dependencies="" dependenciesKind=""/>
      <Unknown index="564" dependencies="" dependenciesKind=""/>
      <Unknown index="565" dependencies="" dependenciesKind=""/>
      <Unknown index="566" dependencies="" dependenciesKind=""/>
      <Unknown index="567" dependencies="" dependenciesKind=""/>
      <Unknown index="568" dependencies="" dependenciesKind=""/>
      <Unknown index="569" dependencies="" dependenciesKind=""/>
      <Unknown index="570" dependencies="" dependenciesKind=""/>
      <Unknown index="571" dependencies="" dependenciesKind=""/>
      <Unknown index="572" dependencies="" dependenciesKind=""/>
      <Unknown index="573" dependencies="" dependenciesKind=""/>
      <Unknown index="574" dependencies="" dependenciesKind=""/>
      <Unknown index="575" dependencies="" dependenciesKind=""/>
      <Unknown index="576" dependencies="" dependenciesKind=""/>
      <Unknown index="577" dependencies="" dependenciesKind=""/>
      <Unknown index="578" dependencies="" dependenciesKind=""/>
      <Unknown index="579" dependencies="" dependenciesKind=""/>
      <Unknown index="580" dependencies="" dependenciesKind=""/>
      <Unknown index="581" dependencies="" dependenciesKind=""/>
      <Unknown index="582" dependencies="" dependenciesKind=""/>
      <Unknown index="583" dependencies="" dependenciesKind=""/>
      <Unknown index="584" dependencies="" dependenciesKind=""/>
      <Unknown index="585" dependencies="" dependenciesKind=""/>
      <Unknown index="586" dependencies="" dependenciesKind=""/>
      <Unknown index="587" dependencies="" dependenciesKind=""/>
      <Unknown index="588" dependencies="" dependenciesKind=""/>
      <Unknown index="589" dependencies="" dependenciesKind=""/>
      <Unknown index="590" dependencies="" dependenciesKind=""/>
      <Unknown index="591" dependencies="" dependenciesKind=""/>
      <Unknown index="592" dependencies="" dependenciesKind=""/>
      <Unknown index="593" dependencies="" dependenciesKind=""/>
      <Unknown index="594" dependencies="" dependenciesKind=""/>
      <Unknown index="595" dependencies="" dependenciesKind=""/>
      <Unknown index="596" dependencies="" dependenciesKind=""/>
      <Unknown index="597" dependencies="" dependenciesKind=""/>
      <Unknown index="598" dependencies="" dependenciesKind=""/>
      <Unknown index="599" dependencies="" dependenciesKind=""/>
      <Unknown index="600" dependencies="" dependenciesKind=""/>
      <Unknown index="601" dependencies="" dependenciesKind=""/>
      <Unknown index="602" dependencies="" dependenciesKind=""/>
      <Unknown index="603" dependencies="" dependenciesKind=""/>
      <Unknown index="604" dependencies="" dependenciesKind=""/>
      <Unknown index="605" dependencies="" dependenciesKind=""/>
      <Unknown index="606" dependencies="" dependenciesKind=""/>
      <Unknown index="607" dependencies="" dependenciesKind=""/>
      <Unknown index="608" dependencies="" dependenciesKind=""/>
      <Unknown index="609" dependencies="" dependenciesKind=""/>
      <Unknown index="610" dependencies="" dependenciesKind=""/>
      <Unknown index="611" dependencies="" dependenciesKind=""/>
      <Unknown index="612" dependencies="" dependenciesKind=""/>
      <Unknown index="613" dependencies="" dependenciesKind=""/>
      <Unknown index="614" dependencies="" dependenciesKind=""/>
      <Unknown index="615" dependencies="" dependenciesKind=""/>
      <Unknown index="616" dependencies="" dependenciesKind=""/>
      <Unknown index="617" dependencies="" dependenciesKind=""/>
      <Unknown index="618" dependencies="" dependenciesKind=""/>
      <Unknown index="619" dependencies="" dependenciesKind=""/>
      <Unknown index="620" dependencies="" dependenciesKind=""/>
      <Unknown index="621" dependencies="" dependenciesKind=""/>
      <Unknown index="622" dependencies="" dependenciesKind=""/>
      <Unknown index="623" dependencies="" dependenciesKind=""/>
      <Unknown index="624" dependencies="" dependenciesKind=""/>
      <Unknown index="625" dependencies="" dependenciesKind=""/>
      <Unknown index="626" dependencies="" dependenciesKind=""/>
      <Unknown index="627" dependencies="" dependenciesKind=""/>
      <Unknown index="628" dependencies="" dependenciesKind=""/>
      <Unknown index="629" dependencies="" dependenciesKind=""/>
      <Unknown index="630" dependencies="" dependenciesKind=""/>
      <Unknown index="631" dependencies="" dependenciesKind=""/>
      <Unknown index="632" dependencies="" dependenciesKind=""/>
      <Unknown index="633" dependencies="" dependenciesKind=""/>
      <Unknown index="634" dependencies="" dependenciesKind=""/>
      <Unknown index="635" dependencies="" dependenciesKind=""/>
      <Unknown index="636" dependencies="" dependenciesKind=""/>
      <Unknown index="637" dependencies="" dependenciesKind=""/>
      <Unknown index="638" dependencies="" dependenciesKind=""/>
      <Unknown index="639" dependencies="" dependenciesKind=""/>
      <Unknown index="640" dependencies="" dependenciesKind=""/>
      <Unknown index="641" dependencies="" dependenciesKind=""/>
      <Unknown index="642" dependencies="" dependenciesKind=""/>
      <Unknown index="643" dependencies="" dependenciesKind=""/>
      <Unknown index="644" dependencies="" dependenciesKind=""/>
      <Unknown index="645" dependencies="" dependenciesKind=""/>
      <Unknown index="646" dependencies="" dependenciesKind=""/>
      <Unknown index="647" dependencies="" dependenciesKind=""/>
      <Unknown index="648" dependencies="" dependenciesKind=""/>
      <Unknown index="649" dependencies="" dependenciesKind=""/>
      <Unknown index="650" dependencies="" dependenciesKind=""/>
      <Unknown index="651" dependencies="" dependenciesKind=""/>
      <Unknown index="652" dependencies="" dependenciesKind=""/>
      <Unknown index="653" dependencies="" dependenciesKind=""/>
      <Unknown index="654" dependencies="" dependenciesKind=""/>
      <Unknown index="655" dependencies="" dependenciesKind=""/>
      <Unknown index="656" dependencies="" dependenciesKind=""/>
      <Unknown index="657" dependencies="" dependenciesKind=""/>
      <Unknown index="658" dependencies="" dependenciesKind=""/>
      <Unknown index="659" dependencies="" dependenciesKind=""/>
      <Unknown index="660" dependencies="" dependenciesKind=""/>
      <Unknown index="661" dependencies="" dependenciesKind=""/>
      <Unknown index="662" dependencies="" dependenciesKind=""/>
      <Unknown index="663" dependencies="" dependenciesKind=""/>
      <Unknown index="664" dependencies="" dependenciesKind=""/>
      <Unknown index="665" dependencies="" dependenciesKind=""/>
      <Unknown index="666" dependencies="" dependenciesKind=""/>
      <Unknown index="667" dependencies="" dependenciesKind=""/>
      <Unknown index="668" dependencies="" dependenciesKind=""/>
      <Unknown index="669" dependencies="" dependenciesKind=""/>
      <Unknown index="670" dependencies="" dependenciesKind=""/>
      <Unknown index="671" dependencies="" dependenciesKind=""/>
      <Unknown index="672" dependencies="" dependenciesKind=""/>
      <Unknown index="673" dependencies="" dependenciesKind=""/>
      <Unknown index="674" dependencies="" dependenciesKind=""/>
      <Unknown index="675" dependencies="" dependenciesKind=""/>
      <Unknown index="676" dependencies="" dependenciesKind=""/>
      <Unknown index="677" dependencies="" dependenciesKind=""/>
      <Unknown index="678" dependencies="" dependenciesKind=""/>
      <Unknown index="679" dependencies="" dependenciesKind=""/>
      <Unknown index="680" dependencies="" dependenciesKind=""/>
      <Unknown index="681" dependencies="" dependenciesKind=""/>
      <Unknown index="682" dependencies="" dependenciesKind=""/>
      <Unknown index="683" dependencies="" dependenciesKind=""/>
      <Unknown index="684" dependencies="" dependenciesKind=""/>
      <Unknown index="685" dependencies="" dependenciesKind=""/>
      <Unknown index="686" dependencies="" dependenciesKind=""/>
      <Unknown index="687" dependencies="" dependenciesKind=""/>
      <Unknown index="688" dependencies="" dependenciesKind=""/>
      <Unknown index="689" dependencies="" dependenciesKind=""/>
      <Unknown index="690" dependencies="" dependenciesKind=""/>
      <Unknown index="691" dependencies="" dependenciesKind=""/>
      <Unknown index="692" dependencies="" dependenciesKind=""/>
      <Unknown index="693" dependencies="" dependenciesKind=""/>
      <Unknown index="694" dependencies="" dependenciesKind=""/>
      <Unknown index="695" dependencies="" dependenciesKind=""/>
      <Unknown index="696" dependencies="" dependenciesKind=""/>
      <Unknown index="697" dependencies="" dependenciesKind=""/>
      <Unknown index="698" dependencies="" dependenciesKind=""/>
      <Unknown index="699" dependencies="" dependenciesKind=""/>
      <Unknown index="700" dependencies="" dependenciesKind=""/>
      <Unknown index="701" dependencies="" dependenciesKind=""/>
      <Unknown index="702" dependencies="" dependenciesKind=""/>
      <Unknown index="703" dependencies="" dependenciesKind=""/>
      <Unknown index="704" dependencies="" dependenciesKind=""/>
      <Unknown index="705" dependencies="" dependenciesKind=""/>
      <Unknown index="706" dependencies="" dependenciesKind=""/>
      <Unknown index="707" dependencies="" dependenciesKind=""/>
      <Unknown index="708" dependencies="" dependenciesKind=""/>
      <Unknown index="709" dependencies="" dependenciesKind=""/>
      <Unknown index="710" dependencies="" dependenciesKind=""/>
      <Unknown index="711" dependencies="" dependenciesKind=""/>
      <Unknown index="712" dependencies="" dependenciesKind=""/>
      <Unknown index="713" dependencies="" dependenciesKind=""/>
      <Unknown index="714" dependencies="" dependenciesKind=""/>
      <Unknown index="715" dependencies="" dependenciesKind=""/>
      <Unknown index="716" dependencies="" dependenciesKind=""/>
      <Unknown index="717" dependencies="" dependenciesKind=""/>
      <Unknown index="718" dependencies="" dependenciesKind=""/>
      <Unknown index="719" dependencies="" dependenciesKind=""/>
      <Unknown index="720" dependencies="" dependenciesKind=""/>
      <Unknown index="721" dependencies="" dependenciesKind=""/>
      <Unknown index="722" dependencies="" dependenciesKind=""/>
      <Unknown index="723" dependencies="" dependenciesKind=""/>
      <Unknown index="724" dependencies="" dependenciesKind=""/>
      <Unknown index="725" dependencies="" dependenciesKind=""/>
      <Unknown index="726" dependencies="" dependenciesKind=""/>
      <Unknown index="727" dependencies="" dependenciesKind=""/>
      <Unknown index="728" dependencies="" dependenciesKind=""/>
      <Unknown index="729" dependencies="" dependenciesKind=""/>
      <Unknown index="730" dependencies="" dependenciesKind=""/>
      <Unknown index="731" dependencies="" dependenciesKind=""/>
      <Unknown index="732" dependencies="" dependenciesKind=""/>
      <Unknown index="733" dependencies="" dependenciesKind=""/>
      <Unknown index="734" dependencies="" dependenciesKind=""/>
      <Unknown index="735" dependencies="" dependenciesKind=""/>
      <Unknown index="736" dependencies="" dependenciesKind=""/>
      <Unknown index="737" dependencies="" dependenciesKind=""/>
      <Unknown index="738" dependencies="" dependenciesKind=""/>
      <Unknown index="739" dependencies="" dependenciesKind=""/>
      <Unknown index="740" dependencies="" dependenciesKind=""/>
      <Unknown index="741" dependencies="" dependenciesKind=""/>
      <Unknown index="742" dependencies="" dependenciesKind=""/>
      <Unknown index="743" dependencies="" dependenciesKind=""/>
      <Unknown index="744" dependencies="" dependenciesKind=""/>
      <Unknown index="745" dependencies="" dependenciesKind=""/>
      <Unknown index="746" dependencies="" dependenciesKind=""/>
      <Unknown index="747" dependencies="" dependenciesKind=""/>
      <Unknown index="748" dependencies="" dependenciesKind=""/>
      <Unknown index="749" dependencies="" dependenciesKind=""/>
      <Unknown index="750" dependencies="" dependenciesKind=""/>
      <Unknown index="751" dependencies="" dependenciesKind=""/>
      <Unknown index="752" dependencies="" dependenciesKind=""/>
      <Unknown index="753" dependencies="" dependenciesKind=""/>
      <Unknown index="754" dependencies="" dependenciesKind=""/>
      <Unknown index="755" dependencies="" dependenciesKind=""/>
      <Unknown index="756" dependencies="" dependenciesKind=""/>
      <Unknown index="757" dependencies="" dependenciesKind=""/>
      <Unknown index="758" dependencies="" dependenciesKind=""/>
      <Unknown index="759" dependencies="" dependenciesKind=""/>
      <Unknown index="760" dependencies="" dependenciesKind=""/>
      <Unknown index="761" dependencies="" dependenciesKind=""/>
      <Unknown index="762" dependencies="" dependenciesKind=""/>
      <Unknown index="763" dependencies="" dependenciesKind=""/>
      <Unknown index="764" dependencies="" dependenciesKind=""/>
      <Unknown index="765" dependencies="" dependenciesKind=""/>
      <Unknown index="766" dependencies="" dependenciesKind=""/>
      <Unknown index="767" dependencies="" dependenciesKind=""/>
      <Unknown index="768" dependencies="" dependenciesKind=""/>
      <Unknown index="769" dependencies="" dependenciesKind=""/>
      <Unknown index="770" dependencies="" dependenciesKind=""/>
      <Unknown index="771" dependencies="" dependenciesKind=""/>
      <Unknown index="772" dependencies="" dependenciesKind=""/>
      <Unknown index="773" dependencies="" dependenciesKind=""/>
      <Unknown index="774" dependencies="" dependenciesKind=""/>
      <Unknown index="775" dependencies="" dependenciesKind=""/>
      <Unknown index="776" dependencies="" dependenciesKind=""/>
      <Unknown index="777" dependencies="" dependenciesKind=""/>
      <Unknown index="778" dependencies="" dependenciesKind=""/>
      <Unknown index="779" dependencies="" dependenciesKind=""/>
      <Unknown index="780" dependencies="" dependenciesKind=""/>
      <Unknown index="781" dependencies="" dependenciesKind=""/>
      <Unknown index="782" dependencies="" dependenciesKind=""/>
      <Unknown index="783" dependencies="" dependenciesKind=""/>
      <Unknown index="784" dependencies="" dependenciesKind=""/>
      <Unknown index="785" dependencies="" dependenciesKind=""/>
      <Unknown index="786" dependencies="" dependenciesKind=""/>
      <Unknown index="787" dependencies="" dependenciesKind=""/>
      <Unknown index="788" dependencies="" dependenciesKind=""/>
      <Unknown index="789" dependencies="" dependenciesKind=""/>
      <Unknown index="790" dependencies="" dependenciesKind=""/>
      <Unknown index="791" dependencies="" dependenciesKind=""/>
      <Unknown index="792" dependencies="" dependenciesKind=""/>
      <Unknown index="793" dependencies="" dependenciesKind=""/>
      <Unknown index="794" dependencies="" dependenciesKind=""/>
      <Unknown index="795" dependencies="" dependenciesKind=""/>
      <Unknown index="796" dependencies="" dependenciesKind=""/>
      <Unknown index="797" dependencies="" dependenciesKind=""/>
      <Unknown index="798" dependencies="" dependenciesKind=""/>
      <Unknown index="799" dependencies="" dependenciesKind=""/>
      <Unknown index="800" dependencies="" dependenciesKind=""/>
      <Unknown index="801" dependencies="" dependenciesKind=""/>
      <Unknown index="802" dependencies="" dependenciesKind=""/>
      <Unknown index="803" dependencies="" dependenciesKind=""/>
      <Unknown index="804" dependencies="" dependenciesKind=""/>
      <Unknown index="805" dependencies="" dependenciesKind=""/>
      <Unknown index="806" dependencies="" dependenciesKind=""/>
      <Unknown index="807" dependencies="" dependenciesKind=""/>
      <Unknown index="808" dependencies="" dependenciesKind=""/>
      <Unknown index="809" dependencies="" dependenciesKind=""/>
      <Unknown index="810" dependencies="" dependenciesKind=""/>
      <Unknown index="811" dependencies="" dependenciesKind=""/>
      <Unknown index="812" dependencies="" dependenciesKind=""/>
      <Unknown index="813" dependencies="" dependenciesKind=""/>
      <Unknown index="814" dependencies="" dependenciesKind=""/>
      <Unknown index="815" dependencies="" dependenciesKind=""/>
      <Unknown index="816" dependencies="" dependenciesKind=""/>
      <Unknown index="817" dependencies="" dependenciesKind=""/>
      <Unknown index="818" dependencies="" dependenciesKind=""/>
      <Unknown index="819" dependencies="" dependenciesKind=""/>
      <Unknown index="820" dependencies="" dependenciesKind=""/>
      <Unknown index="821" dependencies="" dependenciesKind=""/>
      <Unknown index="822" dependencies="" dependenciesKind=""/>
      <Unknown index="823" dependencies="" dependenciesKind=""/>
      <Unknown index="824" dependencies="" dependenciesKind=""/>
      <Unknown index="825" dependencies="" dependenciesKind=""/>
      <Unknown index="826" dependencies="" dependenciesKind=""/>
      <Unknown index="827" dependencies="" dependenciesKind=""/>
      <Unknown index="828" dependencies="" dependenciesKind=""/>
      <Unknown index="829" dependencies="" dependenciesKind=""/>
      <Unknown index="830" dependencies="" dependenciesKind=""/>
      <Unknown index="831" dependencies="" dependenciesKind=""/>
      <Unknown index="832" dependencies="" dependenciesKind=""/>
      <Unknown index="833" dependencies="" dependenciesKind=""/>
      <Unknown index="834" dependencies="" dependenciesKind=""/>
      <Unknown index="835" dependencies="" dependenciesKind=""/>
      <Unknown index="836" dependencies="" dependenciesKind=""/>
      <Unknown index="837" dependencies="" dependenciesKind=""/>
      <Unknown index="838" dependencies="" dependenciesKind=""/>
      <Unknown index="839" dependencies="" dependenciesKind=""/>
      <Unknown index="840" dependencies="" dependenciesKind=""/>
      <Unknown index="841" dependencies="" dependenciesKind=""/>
      <Unknown index="842" dependencies="" dependenciesKind=""/>
      <Unknown index="843" dependencies="" dependenciesKind=""/>
      <Unknown index="844" dependencies="" dependenciesKind=""/>
      <Unknown index="845" dependencies="" dependenciesKind=""/>
      <Unknown index="846" dependencies="" dependenciesKind=""/>
      <Unknown index="847" dependencies="" dependenciesKind=""/>
      <Unknown index="848" dependencies="" dependenciesKind=""/>
      <Unknown index="849" dependencies="" dependenciesKind=""/>
      <Unknown index="850" dependencies="" dependenciesKind=""/>
      <Unknown index="851" dependencies="" dependenciesKind=""/>
      <Unknown index="852" dependencies="" dependenciesKind=""/>
      <Unknown index="853" dependencies="" dependenciesKind=""/>
      <Unknown index="854" dependencies="" dependenciesKind=""/>
      <Unknown index="855" dependencies="" dependenciesKind=""/>
      <Unknown index="856" dependencies="" dependenciesKind=""/>
      <Unknown index="857" dependencies="" dependenciesKind=""/>
      <Unknown index="858" dependencies="" dependenciesKind=""/>
      <Unknown index="859" dependencies="" dependenciesKind=""/>
      <Unknown index="860" dependencies="" dependenciesKind=""/>
      <Unknown index="861" dependencies="" dependenciesKind=""/>
      <Unknown index="862" dependencies="" dependenciesKind=""/>
      <Unknown index="863" dependencies="" dependenciesKind=""/>
      <Unknown index="864" dependencies="" dependenciesKind=""/>
      <Unknown index="865" dependencies="" dependenciesKind=""/>
      <Unknown index="866" dependencies="" dependenciesKind=""/>
      <Unknown index="867" dependencies="" dependenciesKind=""/>
      <Unknown index="868" dependencies="" dependenciesKind=""/>
      <Unknown index="869" dependencies="" dependenciesKind=""/>
      <Unknown index="870" dependencies="" dependenciesKind=""/>
      <Unknown index="871" dependencies="" dependenciesKind=""/>
      <Unknown index="872" dependencies="" dependenciesKind=""/>
      <Unknown index="873" dependencies="" dependenciesKind=""/>
      <Unknown index="874" dependencies="" dependenciesKind=""/>
      <Unknown index="875" dependencies="" dependenciesKind=""/>
      <Unknown index="876" dependencies="" dependenciesKind=""/>
      <Unknown index="877" dependencies="" dependenciesKind=""/>
      <Unknown index="878" dependencies="" dependenciesKind=""/>
      <Unknown index="879" dependencies="" dependenciesKind=""/>
      <Unknown index="880" dependencies="" dependenciesKind=""/>
      <Unknown index="881" dependencies="" dependenciesKind=""/>
      <Unknown index="882" dependencies="" dependenciesKind=""/>
      <Unknown index="883" dependencies="" dependenciesKind=""/>
      <Unknown index="884" dependencies="" dependenciesKind=""/>
      <Unknown index="885" dependencies="" dependenciesKind=""/>
      <Unknown index="886" dependencies="" dependenciesKind=""/>
      <Unknown index="887" dependencies="" dependenciesKind=""/>
      <Unknown index="888" dependencies="" dependenciesKind=""/>
      <Unknown index="889" dependencies="" dependenciesKind=""/>
      <Unknown index="890" dependencies="" dependenciesKind=""/>
      <Unknown index="891" dependencies="" dependenciesKind=""/>
      <Unknown index="892" dependencies="" dependenciesKind=""/>
      <Unknown index="893" dependencies="" dependenciesKind=""/>
      <Unknown index="894" dependencies="" dependenciesKind=""/>
      <Unknown index="895" dependencies="" dependenciesKind=""/>
      <Unknown index="896" dependencies="" dependenciesKind=""/>
      <Unknown index="897" dependencies="" dependenciesKind=""/>
      <Unknown index="898" dependencies="" dependenciesKind=""/>
      <Unknown index="899" dependencies="" dependenciesKind=""/>
      <Unknown index="900" dependencies="" dependenciesKind=""/>
      <Unknown index="901" dependencies="" dependenciesKind=""/>
      <Unknown index="902" dependencies="" dependenciesKind=""/>
      <Unknown index="903" dependencies="" dependenciesKind=""/>
      <Unknown index="904" dependencies="" dependenciesKind=""/>
      <Unknown index="905" dependencies="" dependenciesKind=""/>
      <Unknown index="906" dependencies="" dependenciesKind=""/>
      <Unknown index="907" dependencies="" dependenciesKind=""/>
      <Unknown index="908" dependencies="" dependenciesKind=""/>
      <Unknown index="909" dependencies="" dependenciesKind=""/>
      <Unknown index="910" dependencies="" dependenciesKind=""/>
      <Unknown index="911" dependencies="" dependenciesKind=""/>
      <Unknown index="912" dependencies="" dependenciesKind=""/>
      <Unknown index="913" dependencies="" dependenciesKind=""/>
      <Unknown index="914" dependencies="" dependenciesKind=""/>
      <Unknown index="915" dependencies="" dependenciesKind=""/>
      <Unknown index="916" dependencies="" dependenciesKind=""/>
      <Unknown index="917" dependencies="" dependenciesKind=""/>
      <Unknown index="918" dependencies="" dependenciesKind=""/>
      <Unknown index="919" dependencies="" dependenciesKind=""/>
      <Unknown index="920" dependencies="" dependenciesKind=""/>
      <Unknown index="921" dependencies="" dependenciesKind=""/>
      <Unknown index="922" dependencies="" dependenciesKind=""/>
      <Unknown index="923" dependencies="" dependenciesKind=""/>
      <Unknown index="924" dependencies="" dependenciesKind=""/>
      <Unknown index="925" dependencies="" dependenciesKind=""/>
      <Unknown index="926" dependencies="" dependenciesKind=""/>
      <Unknown index="927" dependencies="" dependenciesKind=""/>
      <Unknown index="928" dependencies="" dependenciesKind=""/>
      <Unknown index="929" dependencies="" dependenciesKind=""/>
      <Unknown index="930" dependencies="" dependenciesKind=""/>
      <Unknown index="931" dependencies="" dependenciesKind=""/>
      <Unknown index="932" dependencies="" dependenciesKind=""/>
      <Unknown index="933" dependencies="" dependenciesKind=""/>
      <Unknown index="934" dependencies="" dependenciesKind=""/>
      <Unknown index="935" dependencies="" dependenciesKind=""/>
      <Unknown index="936" dependencies="" dependenciesKind=""/>
      <Unknown index="937" dependencies="" dependenciesKind=""/>
      <Unknown index="938" dependencies="" dependenciesKind=""/>
      <Unknown index="939" dependencies="" dependenciesKind=""/>
      <Unknown index="940" dependencies="" dependenciesKind=""/>
      <Unknown index="941" dependencies="" dependenciesKind=""/>
      <Unknown index="942" dependencies="" dependenciesKind=""/>
      <Unknown index="943" dependencies="" dependenciesKind=""/>
      <Unknown index="944" dependencies="" dependenciesKind=""/>
      <Unknown index="945" dependencies="" dependenciesKind=""/>
      <Unknown index="946" dependencies="" dependenciesKind=""/>
      <Unknown index="947" dependencies="" dependenciesKind=""/>
      <Unknown index="948" dependencies="" dependenciesKind=""/>
      <Unknown index="949" dependencies="" dependenciesKind=""/>
      <Unknown index="950" dependencies="" dependenciesKind=""/>
      <Unknown index="951" dependencies="" dependenciesKind=""/>
      <Unknown index="952" dependencies="" dependenciesKind=""/>
      <Unknown index="953" dependencies="" dependenciesKind=""/>
      <Unknown index="954" dependencies="" dependenciesKind=""/>
      <Unknown index="955" dependencies="" dependenciesKind=""/>
      <Unknown index="956" dependencies="" dependenciesKind=""/>
      <Unknown index="957" dependencies="" dependenciesKind=""/>
      <Unknown index="958" dependencies="" dependenciesKind=""/>
      <Unknown index="959" dependencies="" dependenciesKind=""/>
      <Unknown index="960" dependencies="" dependenciesKind=""/>
      <Unknown index="961" dependencies="" dependenciesKind=""/>
      <Unknown index="962" dependencies="" dependenciesKind=""/>
      <Unknown index="963" dependencies="" dependenciesKind=""/>
      <Unknown index="964" dependencies="" dependenciesKind=""/>
      <Unknown index="965" dependencies="" dependenciesKind=""/>
      <Unknown index="966" dependencies="" dependenciesKind=""/>
      <Unknown index="967" dependencies="" dependenciesKind=""/>
      <Unknown index="968" dependencies="" dependenciesKind=""/>
      <Unknown index="969" dependencies="" dependenciesKind=""/>
      <Unknown index="970" dependencies="" dependenciesKind=""/>
      <Unknown index="971" dependencies="" dependenciesKind=""/>
      <Unknown index="972" dependencies="" dependenciesKind=""/>
      <Unknown index="973" dependencies="" dependenciesKind=""/>
      <Unknown index="974" dependencies="" dependenciesKind=""/>
      <Unknown index="975" dependencies="" dependenciesKind=""/>
      <Unknown index="976" dependencies="" dependenciesKind=""/>
      <Unknown index="977" dependencies="" dependenciesKind=""/>
      <Unknown index="978" dependencies="" dependenciesKind=""/>
      <Unknown index="979" dependencies="" dependenciesKind=""/>
      <Unknown index="980" dependencies="" dependenciesKind=""/>
      <Unknown index="981" dependencies="" dependenciesKind=""/>
      <Unknown index="982" dependencies="" dependenciesKind=""/>
      <Unknown index="983" dependencies="" dependenciesKind=""/>
      <Unknown index="984" dependencies="" dependenciesKind=""/>
      <Unknown index="985" dependencies="" dependenciesKind=""/>
      <Unknown index="986" dependencies="" dependenciesKind=""/>
      <Unknown index="987" dependencies="" dependenciesKind=""/>
      <Unknown index="988" dependencies="" dependenciesKind=""/>
      <Unknown index="989" dependencies="" dependenciesKind=""/>
      <Unknown index="990" dependencies="" dependenciesKind=""/>
      <Unknown index="991" dependencies="" dependenciesKind=""/>
      <Unknown index="992" dependencies="" dependenciesKind=""/>
      <Unknown index="993" dependencies="" dependenciesKind=""/>
      <Unknown index="994" dependencies="" dependenciesKind=""/>
      <Unknown index="995" dependencies="" dependenciesKind=""/>
      <Unknown index="996" dependencies="" dependenciesKind=""/>
      <Unknown index="997" dependencies="" dependenciesKind=""/>
      <Unknown index="998" dependencies="" dependenciesKind=""/>
      <Unknown index="999" dependencies="" dependenciesKind=""/>
      <Unknown index="1000" dependencies="" dependenciesKind=""/>
      <Unknown index="1001" dependencies="" dependenciesKind=""/>
      <Unknown index="1002" dependencies="" dependenciesKind=""/>
      <Unknown index="1003" dependencies="" dependenciesKind=""/>
      <Unknown index="1004" dependencies="" dependenciesKind=""/>
      <Unknown index="1005" dependencies="" dependenciesKind=""/>
      <Unknown index="1006" dependencies="" dependenciesKind=""/>
      <Unknown index="1007" dependencies="" dependenciesKind=""/>
      <Unknown index="1008" dependencies="" dependenciesKind=""/>
      <Unknown index="1009" dependencies="" dependenciesKind=""/>
      <Unknown index="1010" dependencies="" dependenciesKind=""/>
      <Unknown index="1011" dependencies="" dependenciesKind=""/>
      <Unknown index="1012" dependencies="" dependenciesKind=""/>
      <Unknown index="1013" dependencies="" dependenciesKind=""/>
      <Unknown index="1014" dependencies="" dependenciesKind=""/>
      <Unknown index="1015" dependencies="" dependenciesKind=""/>
      <Unknown index="1016" dependencies="" dependenciesKind=""/>
      <Unknown index="1017" dependencies="" dependenciesKind=""/>
      <Unknown index="1018" dependencies="" dependenciesKind=""/>
      <Unknown index="1019" dependencies="" dependenciesKind=""/>
      <Unknown index="1020" dependencies="" dependenciesKind=""/>
      <Unknown index="1021" dependencies="" dependenciesKind=""/>
      <Unknown index="1022" dependencies="" dependenciesKind=""/>
      <Unknown index="1023" dependencies="" dependenciesKind=""/>
      <Unknown index="1024" dependencies="" dependenciesKind=""/>
      <Unknown index="1025" dependencies="" dependenciesKind=""/>
      <Unknown index="1026" dependencies="" dependenciesKind=""/>
      <Unknown index="1027" dependencies="" dependenciesKind=""/>
      <Unknown index="1028" dependencies="" dependenciesKind=""/>
      <Unknown index="1029" dependencies="" dependenciesKind=""/>
      <Unknown index="1030" dependencies="" dependenciesKind=""/>
      <Unknown index="1031" dependencies="" dependenciesKind=""/>
      <Unknown index="1032" dependencies="" dependenciesKind=""/>
      <Unknown index="1033" dependencies="" dependenciesKind=""/>
      <Unknown index="1034" dependencies="" dependenciesKind=""/>
      <Unknown index="1035" dependencies="" dependenciesKind=""/>
      <Unknown index="1036" dependencies="" dependenciesKind=""/>
      <Unknown index="1037" dependencies="" dependenciesKind=""/>
      <Unknown index="1038" dependencies="" dependenciesKind=""/>
      <Unknown index="1039" dependencies="" dependenciesKind=""/>
      <Unknown index="1040" dependencies="" dependenciesKind=""/>
      <Unknown index="1041" dependencies="" dependenciesKind=""/>
      <Unknown index="1042" dependencies="" dependenciesKind=""/>
      <Unknown index="1043" dependencies="" dependenciesKind=""/>
      <Unknown index="1044" dependencies="" dependenciesKind=""/>
      <Unknown index="1045" dependencies="" dependenciesKind=""/>
      <Unknown index="1046" dependencies="" dependenciesKind=""/>
      <Unknown index="1047" dependencies="" dependenciesKind=""/>
      <Unknown index="1048" dependencies="" dependenciesKind=""/>
      <Unknown index="1049" dependencies="" dependenciesKind=""/>
      <Unknown index="1050" dependencies="" dependenciesKind=""/>
      <Unknown index="1051" dependencies="" dependenciesKind=""/>
      <Unknown index="1052" dependencies="" dependenciesKind=""/>
      <Unknown index="1053" dependencies="" dependenciesKind=""/>
      <Unknown index="1054" dependencies="" dependenciesKind=""/>
      <Unknown index="1055" dependencies="" dependenciesKind=""/>
      <Unknown index="1056" dependencies="" dependenciesKind=""/>
      <Unknown index="1057" dependencies="" dependenciesKind=""/>
      <Unknown index="1058" dependencies="" dependenciesKind=""/>
      <Unknown index="1059" dependencies="" dependenciesKind=""/>
      <Unknown index="1060" dependencies="" dependenciesKind=""/>
      <Unknown index="1061" dependencies="" dependenciesKind=""/>
      <Unknown index="1062" dependencies="" dependenciesKind=""/>
      <Unknown index="1063" dependencies="" dependenciesKind=""/>
      <Unknown index="1064" dependencies="" dependenciesKind=""/>
      <Unknown index="1065" dependencies="" dependenciesKind=""/>
      <Unknown index="1066" dependencies="" dependenciesKind=""/>
      <Unknown index="1067" dependencies="" dependenciesKind=""/>
      <Unknown index="1068" dependencies="" dependenciesKind=""/>
      <Unknown index="1069" dependencies="" dependenciesKind=""/>
      <Unknown index="1070" dependencies="" dependenciesKind=""/>
      <Unknown index="1071" dependencies="" dependenciesKind=""/>
      <Unknown index="1072" dependencies="" dependenciesKind=""/>
      <Unknown index="1073" dependencies="" dependenciesKind=""/>
      <Unknown index="1074" dependencies="" dependenciesKind=""/>
      <Unknown index="1075" dependencies="" dependenciesKind=""/>
      <Unknown index="1076" dependencies="" dependenciesKind=""/>
      <Unknown index="1077" dependencies="" dependenciesKind=""/>
      <Unknown index="1078" dependencies="" dependenciesKind=""/>
      <Unknown index="1079" dependencies="" dependenciesKind=""/>
      <Unknown index="1080" dependencies="" dependenciesKind=""/>
      <Unknown index="1081" dependencies="" dependenciesKind=""/>
      <Unknown index="1082" dependencies="" dependenciesKind=""/>
      <Unknown index="1083" dependencies="" dependenciesKind=""/>
      <Unknown index="1084" dependencies="" dependenciesKind=""/>
      <Unknown index="1085" dependencies="" dependenciesKind=""/>
      <Unknown index="1086" dependencies="" dependenciesKind=""/>
      <Unknown index="1087" dependencies="" dependenciesKind=""/>
      <Unknown index="1088" dependencies="" dependenciesKind=""/>
      <Unknown index="1089" dependencies="" dependenciesKind=""/>
      <Unknown index="1090" dependencies="" dependenciesKind=""/>
      <Unknown index="1091" dependencies="" dependenciesKind=""/>
      <Unknown index="1092" dependencies="" dependenciesKind=""/>
      <Unknown index="1093" dependencies="" dependenciesKind=""/>
      <Unknown index="1094" dependencies="" dependenciesKind=""/>
      <Unknown index="1095" dependencies="" dependenciesKind=""/>
      <Unknown index="1096" dependencies="" dependenciesKind=""/>
      <Unknown index="1097" dependencies="" dependenciesKind=""/>
      <Unknown index="1098" dependencies="" dependenciesKind=""/>
      <Unknown index="1099" dependencies="" dependenciesKind=""/>
      <Unknown index="1100" dependencies="" dependenciesKind=""/>
      <Unknown index="1101" dependencies="" dependenciesKind=""/>
      <Unknown index="1102" dependencies="" dependenciesKind=""/>
      <Unknown index="1103" dependencies="" dependenciesKind=""/>
      <Unknown index="1104" dependencies="" dependenciesKind=""/>
      <Unknown index="1105" dependencies="" dependenciesKind=""/>
      <Unknown index="1106" dependencies="" dependenciesKind=""/>
      <Unknown index="1107" dependencies="" dependenciesKind=""/>
      <Unknown index="1108" dependencies="" dependenciesKind=""/>
      <Unknown index="1109" dependencies="" dependenciesKind=""/>
      <Unknown index="1110" dependencies="" dependenciesKind=""/>
      <Unknown index="1111" dependencies="" dependenciesKind=""/>
      <Unknown index="1112" dependencies="" dependenciesKind=""/>
      <Unknown index="1113" dependencies="" dependenciesKind=""/>
      <Unknown index="1114" dependencies="" dependenciesKind=""/>
      <Unknown index="1115" dependencies="" dependenciesKind=""/>
      <Unknown index="1116" dependencies="" dependenciesKind=""/>
      <Unknown index="1117" dependencies="" dependenciesKind=""/>
      <Unknown index="1118" dependencies="" dependenciesKind=""/>
      <Unknown index="1119" dependencies="" dependenciesKind=""/>
      <Unknown index="1120" dependencies="" dependenciesKind=""/>
      <Unknown index="1121" dependencies="" dependenciesKind=""/>
      <Unknown index="1122" dependencies="" dependenciesKind=""/>
      <Unknown index="1123" dependencies="" dependenciesKind=""/>
      <Unknown index="1124" dependencies="" dependenciesKind=""/>
      <Unknown index="1125" dependencies="" dependenciesKind=""/>
      <Unknown index="1126" dependencies="" dependenciesKind=""/>
      <Unknown index="1127" dependencies="" dependenciesKind=""/>
      <Unknown index="1128" dependencies="" dependenciesKind=""/>
      <Unknown index="1129" dependencies="" dependenciesKind=""/>
      <Unknown index="1130" dependencies="" dependenciesKind=""/>
      <Unknown index="1131" dependencies="" dependenciesKind=""/>
      <Unknown index="1132" dependencies="" dependenciesKind=""/>
      <Unknown index="1133" dependencies="" dependenciesKind=""/>
      <Unknown index="1134" dependencies="" dependenciesKind=""/>
      <Unknown index="1135" dependencies="" dependenciesKind=""/>
      <Unknown index="1136" dependencies="" dependenciesKind=""/>
      <Unknown index="1137" dependencies="" dependenciesKind=""/>
      <Unknown index="1138" dependencies="" dependenciesKind=""/>
      <Unknown index="1139" dependencies="" dependenciesKind=""/>
      <Unknown index="1140" dependencies="" dependenciesKind=""/>
      <Unknown index="1141" dependencies="" dependenciesKind=""/>
      <Unknown index="1142" dependencies="" dependenciesKind=""/>
      <Unknown index="1143" dependencies="" dependenciesKind=""/>
      <Unknown index="1144" dependencies="" dependenciesKind=""/>
      <Unknown index="1145" dependencies="" dependenciesKind=""/>
      <Unknown index="1146" dependencies="" dependenciesKind=""/>
      <Unknown index="1147" dependencies="" dependenciesKind=""/>
      <Unknown index="1148" dependencies="" dependenciesKind=""/>
      <Unknown index="1149" dependencies="" dependenciesKind=""/>
      <Unknown index="1150" dependencies="" dependenciesKind=""/>
      <Unknown index="1151" dependencies="" dependenciesKind=""/>
      <Unknown index="1152" dependencies="" dependenciesKind=""/>
      <Unknown index="1153" dependencies="" dependenciesKind=""/>
      <Unknown index="1154" dependencies="" dependenciesKind=""/>
      <Unknown index="1155" dependencies="" dependenciesKind=""/>
      <Unknown index="1156" dependencies="" dependenciesKind=""/>
      <Unknown index="1157" dependencies="" dependenciesKind=""/>
      <Unknown index="1158" dependencies="" dependenciesKind=""/>
      <Unknown index="1159" dependencies="" dependenciesKind=""/>
      <Unknown index="1160" dependencies="" dependenciesKind=""/>
      <Unknown index="1161" dependencies="" dependenciesKind=""/>
      <Unknown index="1162" dependencies="" dependenciesKind=""/>
      <Unknown index="1163" dependencies="" dependenciesKind=""/>
      <Unknown index="1164" dependencies="" dependenciesKind=""/>
      <Unknown index="1165" dependencies="" dependenciesKind=""/>
      <Unknown index="1166" dependencies="" dependenciesKind=""/>
      <Unknown index="1167" dependencies="" dependenciesKind=""/>
      <Unknown index="1168" dependencies="" dependenciesKind=""/>
      <Unknown index="1169" dependencies="" dependenciesKind=""/>
      <Unknown index="1170" dependencies="" dependenciesKind=""/>
      <Unknown index="1171" dependencies="" dependenciesKind=""/>
      <Unknown index="1172" dependencies="" dependenciesKind=""/>
      <Unknown index="1173" dependencies="" dependenciesKind=""/>
      <Unknown index="1174" dependencies="" dependenciesKind=""/>
      <Unknown index="1175" dependencies="" dependenciesKind=""/>
      <Unknown index="1176" dependencies="" dependenciesKind=""/>
      <Unknown index="1177" dependencies="" dependenciesKind=""/>
      <Unknown index="1178" dependencies="" dependenciesKind=""/>
      <Unknown index="1179" dependencies="" dependenciesKind=""/>
      <Unknown index="1180" dependencies="" dependenciesKind=""/>
      <Unknown index="1181" dependencies="" dependenciesKind=""/>
      <Unknown index="1182" dependencies="" dependenciesKind=""/>
      <Unknown index="1183" dependencies="" dependenciesKind=""/>
      <Unknown index="1184" dependencies="" dependenciesKind=""/>
      <Unknown index="1185" dependencies="" dependenciesKind=""/>
      <Unknown index="1186" dependencies="" dependenciesKind=""/>
      <Unknown index="1187" dependencies="" dependenciesKind=""/>
      <Unknown index="1188" dependencies="" dependenciesKind=""/>
      <Unknown index="1189" dependencies="" dependenciesKind=""/>
      <Unknown index="1190" dependencies="" dependenciesKind=""/>
      <Unknown index="1191" dependencies="" dependenciesKind=""/>
      <Unknown index="1192" dependencies="" dependenciesKind=""/>
      <Unknown index="1193" dependencies="" dependenciesKind=""/>
      <Unknown index="1194" dependencies="" dependenciesKind=""/>
      <Unknown index="1195" dependencies="" dependenciesKind=""/>
      <Unknown index="1196" dependencies="" dependenciesKind=""/>
      <Unknown index="1197" dependencies="" dependenciesKind=""/>
      <Unknown index="1198" dependencies="" dependenciesKind=""/>
      <Unknown index="1199" dependencies="" dependenciesKind=""/>
      <Unknown index="1200" dependencies="" dependenciesKind=""/>
      <Unknown index="1201" dependencies="" dependenciesKind=""/>
      <Unknown index="1202" dependencies="" dependenciesKind=""/>
      <Unknown index="1203" dependencies="" dependenciesKind=""/>
      <Unknown index="1204" dependencies="" dependenciesKind=""/>
      <Unknown index="1205" dependencies="" dependenciesKind=""/>
      <Unknown index="1206" dependencies="" dependenciesKind=""/>
      <Unknown index="1207" dependencies="" dependenciesKind=""/>
      <Unknown index="1208" dependencies="" dependenciesKind=""/>
      <Unknown index="1209" dependencies="" dependenciesKind=""/>
      <Unknown index="1210" dependencies="" dependenciesKind=""/>
      <Unknown index="1211" dependencies="" dependenciesKind=""/>
      <Unknown index="1212" dependencies="" dependenciesKind=""/>
      <Unknown index="1213" dependencies="" dependenciesKind=""/>
      <Unknown index="1214" dependencies="" dependenciesKind=""/>
      <Unknown index="1215" dependencies="" dependenciesKind=""/>
      <Unknown index="1216" dependencies="" dependenciesKind=""/>
      <Unknown index="1217" dependencies="" dependenciesKind=""/>
      <Unknown index="1218" dependencies="" dependenciesKind=""/>
      <Unknown index="1219" dependencies="" dependenciesKind=""/>
      <Unknown index="1220" dependencies="" dependenciesKind=""/>
      <Unknown index="1221" dependencies="" dependenciesKind=""/>
      <Unknown index="1222" dependencies="" dependenciesKind=""/>
      <Unknown index="1223" dependencies="" dependenciesKind=""/>
      <Unknown index="1224" dependencies="" dependenciesKind=""/>
      <Unknown index="1225" dependencies="" dependenciesKind=""/>
      <Unknown index="1226" dependencies="" dependenciesKind=""/>
      <Unknown index="1227" dependencies="" dependenciesKind=""/>
      <Unknown index="1228" dependencies="" dependenciesKind=""/>
      <Unknown index="1229" dependencies="" dependenciesKind=""/>
      <Unknown index="1230" dependencies="" dependenciesKind=""/>
      <Unknown index="1231" dependencies="" dependenciesKind=""/>
      <Unknown index="1232" dependencies="" dependenciesKind=""/>
      <Unknown index="1233" dependencies="" dependenciesKind=""/>
      <Unknown index="1234" dependencies="" dependenciesKind=""/>
      <Unknown index="1235" dependencies="" dependenciesKind=""/>
      <Unknown index="1236" dependencies="" dependenciesKind=""/>
      <Unknown index="1237" dependencies="" dependenciesKind=""/>
      <Unknown index="1238" dependencies="" dependenciesKind=""/>
      <Unknown index="1239" dependencies="" dependenciesKind=""/>
      <Unknown index="1240" dependencies="" dependenciesKind=""/>
      <Unknown index="1241" dependencies="" dependenciesKind=""/>
      <Unknown index="1242" dependencies="" dependenciesKind=""/>
      <Unknown index="1243" dependencies="" dependenciesKind=""/>
      <Unknown index="1244" dependencies="" dependenciesKind=""/>
      <Unknown index="1245" dependencies="" dependenciesKind=""/>
      <Unknown index="1246" dependencies="" dependenciesKind=""/>
      <Unknown index="1247" dependencies="" dependenciesKind=""/>
      <Unknown index="1248" dependencies="" dependenciesKind=""/>
      <Unknown index="1249" dependencies="" dependenciesKind=""/>
      <Unknown index="1250" dependencies="" dependenciesKind=""/>
      <Unknown index="1251" dependencies="" dependenciesKind=""/>
      <Unknown index="1252" dependencies="" dependenciesKind=""/>
      <Unknown index="1253" dependencies="" dependenciesKind=""/>
      <Unknown index="1254" dependencies="" dependenciesKind=""/>
      <Unknown index="1255" dependencies="" dependenciesKind=""/>
      <Unknown index="1256" dependencies="" dependenciesKind=""/>
      <Unknown index="1257" dependencies="" dependenciesKind=""/>
      <Unknown index="1258" dependencies="" dependenciesKind=""/>
      <Unknown index="1259" dependencies="" dependenciesKind=""/>
      <Unknown index="1260" dependencies="" dependenciesKind=""/>
      <Unknown index="1261" dependencies="" dependenciesKind=""/>
      <Unknown index="1262" dependencies="" dependenciesKind=""/>
      <Unknown index="1263" dependencies="" dependenciesKind=""/>
      <Unknown index="1264" dependencies="" dependenciesKind=""/>
      <Unknown index="1265" dependencies="" dependenciesKind=""/>
      <Unknown index="1266" dependencies="" dependenciesKind=""/>
      <Unknown index="1267" dependencies="" dependenciesKind=""/>
      <Unknown index="1268" dependencies="" dependenciesKind=""/>
      <Unknown index="1269" dependencies="" dependenciesKind=""/>
      <Unknown index="1270" dependencies="" dependenciesKind=""/>
      <Unknown index="1271" dependencies="" dependenciesKind=""/>
      <Unknown index="1272" dependencies="" dependenciesKind=""/>
      <Unknown index="1273" dependencies="" dependenciesKind=""/>
      <Unknown index="1274" dependencies="" dependenciesKind=""/>
      <Unknown index="1275" dependencies="" dependenciesKind=""/>
      <Unknown index="1276" dependencies="" dependenciesKind=""/>
      <Unknown index="1277" dependencies="" dependenciesKind=""/>
      <Unknown index="1278" dependencies="" dependenciesKind=""/>
      <Unknown index="1279" dependencies="" dependenciesKind=""/>
      <Unknown index="1280" dependencies="" dependenciesKind=""/>
      <Unknown index="1281" dependencies="" dependenciesKind=""/>
      <Unknown index="1282" dependencies="" dependenciesKind=""/>
      <Unknown index="1283" dependencies="" dependenciesKind=""/>
      <Unknown index="1284" dependencies="" dependenciesKind=""/>
      <Unknown index="1285" dependencies="" dependenciesKind=""/>
      <Unknown index="1286" dependencies="" dependenciesKind=""/>
      <Unknown index="1287" dependencies="" dependenciesKind=""/>
      <Unknown index="1288" dependencies="" dependenciesKind=""/>
      <Unknown index="1289" dependencies="" dependenciesKind=""/>
      <Unknown index="1290" dependencies="" dependenciesKind=""/>
      <Unknown index="1291" dependencies="" dependenciesKind=""/>
      <Unknown index="1292" dependencies="" dependenciesKind=""/>
      <Unknown index="1293" dependencies="" dependenciesKind=""/>
      <Unknown index="1294" dependencies="" dependenciesKind=""/>
      <Unknown index="1295" dependencies="" dependenciesKind=""/>
      <Unknown index="1296" dependencies="" dependenciesKind=""/>
      <Unknown index="1297" dependencies="" dependenciesKind=""/>
      <Unknown index="1298" dependencies="" dependenciesKind=""/>
      <Unknown index="1299" dependencies="" dependenciesKind=""/>
      <Unknown index="1300" dependencies="" dependenciesKind=""/>
      <Unknown index="1301" dependencies="" dependenciesKind=""/>
      <Unknown index="1302" dependencies="" dependenciesKind=""/>
      <Unknown index="1303" dependencies="" dependenciesKind=""/>
      <Unknown index="1304" dependencies="" dependenciesKind=""/>
      <Unknown index="1305" dependencies="" dependenciesKind=""/>
      <Unknown index="1306" dependencies="" dependenciesKind=""/>
      <Unknown index="1307" dependencies="" dependenciesKind=""/>
      <Unknown index="1308" dependencies="" dependenciesKind=""/>
      <Unknown index="1309" dependencies="" dependenciesKind=""/>
      <Unknown index="1310" dependencies="" dependenciesKind=""/>
      <Unknown index="1311" dependencies="" dependenciesKind=""/>
      <Unknown index="1312" dependencies="" dependenciesKind=""/>
      <Unknown index="1313" dependencies="" dependenciesKind=""/>
      <Unknown index="1314" dependencies="" dependenciesKind=""/>
      <Unknown index="1315" dependencies="" dependenciesKind=""/>
      <Unknown index="1316" dependencies="" dependenciesKind=""/>
      <Unknown index="1317" dependencies="" dependenciesKind=""/>
      <Unknown index="1318" dependencies="" dependenciesKind=""/>
      <Unknown index="1319" dependencies="" dependenciesKind=""/>
      <Unknown index="1320" dependencies="" dependenciesKind=""/>
      <Unknown index="1321" dependencies="" dependenciesKind=""/>
      <Unknown index="1322" dependencies="" dependenciesKind=""/>
      <Unknown index="1323" dependencies="" dependenciesKind=""/>
      <Unknown index="1324" dependencies="" dependenciesKind=""/>
      <Unknown index="1325" dependencies="" dependenciesKind=""/>
      <Unknown index="1326" dependencies="" dependenciesKind=""/>
      <Unknown index="1327" dependencies="" dependenciesKind=""/>
      <Unknown index="1328" dependencies="" dependenciesKind=""/>
      <Unknown index="1329" dependencies="" dependenciesKind=""/>
      <Unknown index="1330" dependencies="" dependenciesKind=""/>
      <Unknown index="1331" dependencies="" dependenciesKind=""/>
      <Unknown index="1332" dependencies="" dependenciesKind=""/>
      <Unknown index="1333" dependencies="" dependenciesKind=""/>
      <Unknown index="1334" dependencies="" dependenciesKind=""/>
      <Unknown index="1335" dependencies="" dependenciesKind=""/>
      <Unknown index="1336" dependencies="" dependenciesKind=""/>
      <Unknown index="1337" dependencies="" dependenciesKind=""/>
      <Unknown index="1338" dependencies="" dependenciesKind=""/>
      <Unknown index="1339" dependencies="" dependenciesKind=""/>
      <Unknown index="1340" dependencies="" dependenciesKind=""/>
      <Unknown index="1341" dependencies="" dependenciesKind=""/>
      <Unknown index="1342" dependencies="" dependenciesKind=""/>
      <Unknown index="1343" dependencies="" dependenciesKind=""/>
      <Unknown index="1344" dependencies="" dependenciesKind=""/>
      <Unknown index="1345" dependencies="" dependenciesKind=""/>
      <Unknown index="1346" dependencies="" dependenciesKind=""/>
      <Unknown index="1347" dependencies="" dependenciesKind=""/>
      <Unknown index="1348" dependencies="" dependenciesKind=""/>
      <Unknown index="1349" dependencies="" dependenciesKind=""/>
      <Unknown index="1350" dependencies="" dependenciesKind=""/>
      <Unknown index="1351" dependencies="" dependenciesKind=""/>
      <Unknown index="1352" dependencies="" dependenciesKind=""/>
      <Unknown index="1353" dependencies="" dependenciesKind=""/>
      <Unknown index="1354" dependencies="" dependenciesKind=""/>
      <Unknown index="1355" dependencies="" dependenciesKind=""/>
      <Unknown index="1356" dependencies="" dependenciesKind=""/>
      <Unknown index="1357" dependencies="" dependenciesKind=""/>
      <Unknown index="1358" dependencies="" dependenciesKind=""/>
      <Unknown index="1359" dependencies="" dependenciesKind=""/>
      <Unknown index="1360" dependencies="" dependenciesKind=""/>
      <Unknown index="1361" dependencies="" dependenciesKind=""/>
      <Unknown index="1362" dependencies="" dependenciesKind=""/>
      <Unknown index="1363" dependencies="" dependenciesKind=""/>
      <Unknown index="1364" dependencies="" dependenciesKind=""/>
      <Unknown index="1365" dependencies="" dependenciesKind=""/>
      <Unknown index="1366" dependencies="" dependenciesKind=""/>
      <Unknown index="1367" dependencies="" dependenciesKind=""/>
      <Unknown index="1368" dependencies="" dependenciesKind=""/>
      <Unknown index="1369" dependencies="" dependenciesKind=""/>
      <Unknown index="1370" dependencies="" dependenciesKind=""/>
      <Unknown index="1371" dependencies="" dependenciesKind=""/>
      <Unknown index="1372" dependencies="" dependenciesKind=""/>
      <Unknown index="1375" dependencies="" dependenciesKind=""/>
      <Unknown index="1376" dependencies="" dependenciesKind=""/>
      <Unknown index="1377" dependencies="" dependenciesKind=""/>
      <Unknown index="1378" dependencies="" dependenciesKind=""/>
      <Unknown index="1379" dependencies="" dependenciesKind=""/>
      <Unknown index="1380" dependencies="" dependenciesKind=""/>
      <Unknown index="1381" dependencies="" dependenciesKind=""/>
      <Unknown index="1382" dependencies="" dependenciesKind=""/>
      <Unknown index="1383" dependencies="" dependenciesKind=""/>
      <Unknown index="1384" dependencies="" dependenciesKind=""/>
      <Unknown index="1385" dependencies="" dependenciesKind=""/>
      <Unknown index="1386" dependencies="" dependenciesKind=""/>
      <Unknown index="1387" dependencies="" dependenciesKind=""/>
      <Unknown index="1388" dependencies="" dependenciesKind=""/>
      <Unknown index="1389" dependencies="" dependenciesKind=""/>
      <Unknown index="1390" dependencies="" dependenciesKind=""/>
      <Unknown index="1391" dependencies="" dependenciesKind=""/>
      <Unknown index="1392" dependencies="" dependenciesKind=""/>
      <Unknown index="1393" dependencies="" dependenciesKind=""/>
      <Unknown index="1394" dependencies="" dependenciesKind=""/>
      <Unknown index="1395" dependencies="" dependenciesKind=""/>
      <Unknown index="1396" dependencies="" dependenciesKind=""/>
      <Unknown index="1397" dependencies="" dependenciesKind=""/>
      <Unknown index="1398" dependencies="" dependenciesKind=""/>
      <Unknown index="1399" dependencies="" dependenciesKind=""/>
      <Unknown index="1400" dependencies="" dependenciesKind=""/>
      <Unknown index="1401" dependencies="" dependenciesKind=""/>
      <Unknown index="1402" dependencies="" dependenciesKind=""/>
      <Unknown index="1406" dependencies="" dependenciesKind=""/>
      <Unknown index="1407" dependencies="" dependenciesKind=""/>
      <Unknown index="1408" dependencies="" dependenciesKind=""/>
      <Unknown index="1409" dependencies="" dependenciesKind=""/>
      <Unknown index="1410" dependencies="" dependenciesKind=""/>
      <Unknown index="1411" dependencies="" dependenciesKind=""/>
      <Unknown index="1412" dependencies="" dependenciesKind=""/>
      <Unknown index="1413" dependencies="" dependenciesKind=""/>
      <Unknown index="1414" dependencies="" dependenciesKind=""/>
      <Unknown index="1415" dependencies="" dependenciesKind=""/>
      <Unknown index="1416" dependencies="" dependenciesKind=""/>
      <Unknown index="1417" dependencies="" dependenciesKind=""/>
      <Unknown index="1418" dependencies="" dependenciesKind=""/>
      <Unknown index="1419" dependencies="" dependenciesKind=""/>
      <Unknown index="1420" dependencies="" dependenciesKind=""/>
      <Unknown index="1421" dependencies="" dependenciesKind=""/>
      <Unknown index="1422" dependencies="" dependenciesKind=""/>
      <Unknown index="1423" dependencies="" dependenciesKind=""/>
      <Unknown index="1424" dependencies="" dependenciesKind=""/>
      <Unknown index="1425" dependencies="" dependenciesKind=""/>
      <Unknown index="1426" dependencies="" dependenciesKind=""/>
      <Unknown index="1427" dependencies="" dependenciesKind=""/>
      <Unknown index="1428" dependencies="" dependenciesKind=""/>
      <Unknown index="1429" dependencies="" dependenciesKind=""/>
      <Unknown index="1430" dependencies="" dependenciesKind=""/>
      <Unknown index="1431" dependencies="" dependenciesKind=""/>
      <Unknown index="1432" dependencies="" dependenciesKind=""/>
      <Unknown index="1433" dependencies="" dependenciesKind=""/>
      <Unknown index="1434" dependencies="" dependenciesKind=""/>
      <Unknown index="1435" dependencies="" dependenciesKind=""/>
      <Unknown index="1436" dependencies="" dependenciesKind=""/>
      <Unknown index="1437" dependencies="" dependenciesKind=""/>
      <Unknown index="1438" dependencies="" dependenciesKind=""/>
      <Unknown index="1439" dependencies="" dependenciesKind=""/>
      <Unknown index="1440" dependencies="" dependenciesKind=""/>
      <Unknown index="1441" dependencies="" dependenciesKind=""/>
      <Unknown index="1442" dependencies="" dependenciesKind=""/>
      <Unknown index="1443" dependencies="" dependenciesKind=""/>
      <Unknown index="1444" dependencies="" dependenciesKind=""/>
      <Unknown index="1445" dependencies="" dependenciesKind=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
      <Unknown index="267"/>
      <Unknown index="268"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="271"/>
      <Unknown index="272"/>
      <Unknown index="273"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="282"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="285"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="288"/>
      <Unknown index="289"/>
      <Unknown index="290"/>
      <Unknown index="291"/>
      <Unknown index="292"/>
      <Unknown index="293"/>
      <Unknown index="294"/>
      <Unknown index="295"/>
      <Unknown index="296"/>
      <Unknown index="297"/>
      <Unknown index="298"/>
      <Unknown index="299"/>
      <Unknown index="300"/>
      <Unknown index="301"/>
      <Unknown index="302"/>
      <Unknown index="303"/>
      <Unknown index="304"/>
      <Unknown index="305"/>
      <Unknown index="306"/>
      <Unknown index="307"/>
      <Unknown index="308"/>
      <Unknown index="309"/>
      <Unknown index="310"/>
      <Unknown index="311"/>
      <Unknown index="312"/>
      <Unknown index="313"/>
      <Unknown index="314"/>
      <Unknown index="315"/>
      <Unknown index="316"/>
      <Unknown index="317"/>
      <Unknown index="318"/>
      <Unknown index="319"/>
      <Unknown index="320"/>
      <Unknown index="321"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="324"/>
      <Unknown index="325"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="348"/>
      <Unknown index="349"/>
      <Unknown index="350"/>
      <Unknown index="351"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="354"/>
      <Unknown index="355"/>
      <Unknown index="356"/>
      <Unknown index="357"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
      <Unknown index="362"/>
      <Unknown index="363"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="366"/>
      <Unknown index="367"/>
      <Unknown index="368"/>
      <Unknown index="369"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="372"/>
      <Unknown index="373"/>
      <Unknown index="374"/>
      <Unknown index="375"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="378"/>
      <Unknown index="379"/>
      <Unknown index="380"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
      <Unknown index="385"/>
      <Unknown index="386"/>
      <Unknown index="387"/>
      <Unknown index="388"/>
      <Unknown index="389"/>
      <Unknown index="390"/>
      <Unknown index="391"/>
      <Unknown index="392"/>
      <Unknown index="393"/>
      <Unknown index="394"/>
      <Unknown index="395"/>
      <Unknown index="396"/>
      <Unknown index="397"/>
      <Unknown index="398"/>
      <Unknown index="399"/>
      <Unknown index="400"/>
      <Unknown index="401"/>
      <Unknown index="402"/>
      <Unknown index="403"/>
      <Unknown index="404"/>
      <Unknown index="405"/>
      <Unknown index="406"/>
      <Unknown index="407"/>
      <Unknown index="408"/>
      <Unknown index="409"/>
      <Unknown index="410"/>
      <Unknown index="411"/>
      <Unknown index="412"/>
      <Unknown index="413"/>
      <Unknown index="414"/>
      <Unknown index="415"/>
      <Unknown index="416"/>
      <Unknown index="417"/>
      <Unknown index="418"/>
      <Unknown index="419"/>
      <Unknown index="420"/>
      <Unknown index="421"/>
      <Unknown index="422"/>
      <Unknown index="423"/>
      <Unknown index="424"/>
      <Unknown index="425"/>
      <Unknown index="426"/>
      <Unknown index="427"/>
      <Unknown index="428"/>
      <Unknown index="429"/>
      <Unknown index="430"/>
      <Unknown index="431"/>
      <Unknown index="432"/>
      <Unknown index="433"/>
      <Unknown index="434"/>
      <Unknown index="435"/>
      <Unknown index="436"/>
      <Unknown index="437"/>
      <Unknown index="438"/>
      <Unknown index="439"/>
      <Unknown index="440"/>
      <Unknown index="441"/>
      <Unknown index="442"/>
      <Unknown index="443"/>
      <Unknown index="444"/>
      <Unknown index="445"/>
      <Unknown index="446"/>
      <Unknown index="447"/>
      <Unknown index="448"/>
      <Unknown index="449"/>
      <Unknown index="450"/>
      <Unknown index="451"/>
      <Unknown index="452"/>
      <Unknown index="453"/>
      <Unknown index="454"/>
      <Unknown index="455"/>
      <Unknown index="456"/>
      <Unknown index="457"/>
      <Unknown index="458"/>
      <Unknown index="459"/>
      <Unknown index="460"/>
      <Unknown index="461"/>
      <Unknown index="462"/>
      <Unknown index="463"/>
      <Unknown index="464"/>
      <Unknown index="465"/>
      <Unknown index="466"/>
      <Unknown index="467"/>
      <Unknown index="468"/>
      <Unknown index="469"/>
      <Unknown index="470"/>
      <Unknown index="471"/>
      <Unknown index="472"/>
      <Unknown index="473"/>
      <Unknown index="474"/>
      <Unknown index="475"/>
      <Unknown index="476"/>
      <Unknown index="477"/>
      <Unknown index="478"/>
      <Unknown index="479"/>
      <Unknown index="480"/>
      <Unknown index="481"/>
      <Unknown index="482"/>
      <Unknown index="483"/>
      <Unknown index="484"/>
      <Unknown index="485"/>
      <Unknown index="486"/>
      <Unknown index="487"/>
      <Unknown index="488"/>
      <Unknown index="489"/>
      <Unknown index="490"/>
      <Unknown index="491"/>
      <Unknown index="492"/>
      <Unknown index="493"/>
      <Unknown index="494"/>
      <Unknown index="495"/>
      <Unknown index="496"/>
      <Unknown index="497"/>
      <Unknown index="498"/>
      <Unknown index="499"/>
      <Unknown index="500"/>
      <Unknown index="501"/>
      <Unknown index="502"/>
      <Unknown index="503"/>
      <Unknown index="504"/>
      <Unknown index="505"/>
      <Unknown index="506"/>
      <Unknown index="507"/>
      <Unknown index="508"/>
      <Unknown index="509"/>
      <Unknown index="510"/>
      <Unknown index="511"/>
      <Unknown index="512"/>
      <Unknown index="513"/>
      <Unknown index="514"/>
      <Unknown index="515"/>
      <Unknown index="516"/>
      <Unknown index="517"/>
      <Unknown index="518"/>
      <Unknown index="519"/>
      <Unknown index="520"/>
      <Unknown index="521"/>
      <Unknown index="522"/>
      <Unknown index="523"/>
      <Unknown index="524"/>
      <Unknown index="525"/>
      <Unknown index="526"/>
      <Unknown index="527"/>
      <Unknown index="528"/>
      <Unknown index="529"/>
      <Unknown index="530"/>
      <Unknown index="531"/>
      <Unknown index="532"/>
      <Unknown index="533"/>
      <Unknown index="534"/>
      <Unknown index="535"/>
      <Unknown index="536"/>
      <Unknown index="537"/>
      <Unknown index="538"/>
      <Unknown index="539"/>
      <Unknown index="540"/>
      <Unknown index="541"/>
      <Unknown index="542"/>
      <Unknown index="543"/>
      <Unknown index="544"/>
      <Unknown index="545"/>
      <Unknown index="546"/>
      <Unknown index="547"/>
      <Unknown index="548"/>
      <Unknown index="549"/>
      <Unknown index="550"/>
      <Unknown index="551"/>
      <Unknown index="552"/>
      <Unknown index="553"/>
      <Unknown index="554"/>
      <Unknown index="555"/>
      <Unknown index="556"/>
      <Unknown index="557"/>
      <Unknown index="558"/>
      <Unknown index="559"/>
      <Unknown index="560"/>
      <Unknown index="561"/>
      <Unknown index="562"/>
      <Unknown index="563"/>
      <Unknown index="564"/>
      <Unknown index="565"/>
      <Unknown index="566"/>
      <Unknown index="567"/>
      <Unknown index="568"/>
      <Unknown index="569"/>
      <Unknown index="570"/>
      <Unknown index="571"/>
      <Unknown index="572"/>
      <Unknown index="573"/>
      <Unknown index="574"/>
      <Unknown index="575"/>
      <Unknown index="576"/>
      <Unknown index="577"/>
      <Unknown index="578"/>
      <Unknown index="579"/>
      <Unknown index="580"/>
      <Unknown index="581"/>
      <Unknown index="582"/>
      <Unknown index="583"/>
      <Unknown index="584"/>
      <Unknown index="585"/>
      <Unknown index="586"/>
      <Unknown index="587"/>
      <Unknown index="588"/>
      <Unknown index="589"/>
      <Unknown index="590"/>
      <Unknown index="591"/>
      <Unknown index="592"/>
      <Unknown index="593"/>
      <Unknown index="594"/>
      <Unknown index="595"/>
      <Unknown index="596"/>
      <Unknown index="597"/>
      <Unknown index="598"/>
      <Unknown index="599"/>
      <Unknown index="600"/>
      <Unknown index="601"/>
      <Unknown index="602"/>
      <Unknown index="603"/>
      <Unknown index="604"/>
      <Unknown index="605"/>
      <Unknown index="606"/>
      <Unknown index="607"/>
      <Unknown index="608"/>
      <Unknown index="609"/>
      <Unknown index="610"/>
      <Unknown index="611"/>
      <Unknown index="612"/>
      <Unknown index="613"/>
      <Unknown index="614"/>
      <Unknown index="615"/>
      <Unknown index="616"/>
      <Unknown index="617"/>
      <Unknown index="618"/>
      <Unknown index="619"/>
      <Unknown index="620"/>
      <Unknown index="621"/>
      <Unknown index="622"/>
      <Unknown index="623"/>
      <Unknown index="624"/>
      <Unknown index="625"/>
      <Unknown index="626"/>
      <Unknown index="627"/>
      <Unknown index="628"/>
      <Unknown index="629"/>
      <Unknown index="630"/>
      <Unknown index="631"/>
      <Unknown index="632"/>
      <Unknown index="633"/>
      <Unknown index="634"/>
      <Unknown index="635"/>
      <Unknown index="636"/>
      <Unknown index="637"/>
      <Unknown index="638"/>
      <Unknown index="639"/>
      <Unknown index="640"/>
      <Unknown index="641"/>
      <Unknown index="642"/>
      <Unknown index="643"/>
      <Unknown index="644"/>
      <Unknown index="645"/>
      <Unknown index="646"/>
      <Unknown index="647"/>
      <Unknown index="648"/>
      <Unknown index="649"/>
      <Unknown index="650"/>
      <Unknown index="651"/>
      <Unknown index="652"/>
      <Unknown index="653"/>
      <Unknown index="654"/>
      <Unknown index="655"/>
      <Unknown index="656"/>
      <Unknown index="657"/>
      <Unknown index="658"/>
      <Unknown index="659"/>
      <Unknown index="660"/>
      <Unknown index="661"/>
      <Unknown index="662"/>
      <Unknown index="663"/>
      <Unknown index="664"/>
      <Unknown index="665"/>
      <Unknown index="666"/>
      <Unknown index="667"/>
      <Unknown index="668"/>
      <Unknown index="669"/>
      <Unknown index="670"/>
      <Unknown index="671"/>
      <Unknown index="672"/>
      <Unknown index="673"/>
      <Unknown index="674"/>
      <Unknown index="675"/>
      <Unknown index="676"/>
      <Unknown index="677"/>
      <Unknown index="678"/>
      <Unknown index="679"/>
      <Unknown index="680"/>
      <Unknown index="681"/>
      <Unknown index="682"/>
      <Unknown index="683"/>
      <Unknown index="684"/>
      <Unknown index="685"/>
      <Unknown index="686"/>
      <Unknown index="687"/>
      <Unknown index="688"/>
      <Unknown index="689"/>
      <Unknown index="690"/>
      <Unknown index="691"/>
      <Unknown index="692"/>
      <Unknown index="693"/>
      <Unknown index="694"/>
      <Unknown index="695"/>
      <Unknown index="696"/>
      <Unknown index="697"/>
      <Unknown index="698"/>
      <Unknown index="699"/>
      <Unknown index="700"/>
      <Unknown index="701"/>
      <Unknown index="702"/>
      <Unknown index="703"/>
      <Unknown index="704"/>
      <Unknown index="705"/>
      <Unknown index="706"/>
      <Unknown index="707"/>
      <Unknown index="708"/>
      <Unknown index="709"/>
      <Unknown index="710"/>
      <Unknown index="711"/>
      <Unknown index="712"/>
      <Unknown index="713"/>
      <Unknown index="714"/>
      <Unknown index="715"/>
      <Unknown index="716"/>
      <Unknown index="717"/>
      <Unknown index="718"/>
      <Unknown index="719"/>
      <Unknown index="720"/>
      <Unknown index="721"/>
      <Unknown index="722"/>
      <Unknown index="723"/>
      <Unknown index="724"/>
      <Unknown index="725"/>
      <Unknown index="726"/>
      <Unknown index="727"/>
      <Unknown index="728"/>
      <Unknown index="729"/>
      <Unknown index="730"/>
      <Unknown index="731"/>
      <Unknown index="732"/>
      <Unknown index="733"/>
      <Unknown index="734"/>
      <Unknown index="735"/>
      <Unknown index="736"/>
      <Unknown index="737"/>
      <Unknown index="738"/>
      <Unknown index="739"/>
      <Unknown index="740"/>
      <Unknown index="741"/>
      <Unknown index="742"/>
      <Unknown index="743"/>
      <Unknown index="744"/>
      <Unknown index="745"/>
      <Unknown index="746"/>
      <Unknown index="747"/>
      <Unknown index="748"/>
      <Unknown index="749"/>
      <Unknown index="750"/>
      <Unknown index="751"/>
      <Unknown index="752"/>
      <Unknown index="753"/>
      <Unknown index="754"/>
      <Unknown index="755"/>
      <Unknown index="756"/>
      <Unknown index="757"/>
      <Unknown index="758"/>
      <Unknown index="759"/>
      <Unknown index="760"/>
      <Unknown index="761"/>
      <Unknown index="762"/>
      <Unknown index="763"/>
      <Unknown index="764"/>
      <Unknown index="765"/>
      <Unknown index="766"/>
      <Unknown index="767"/>
      <Unknown index="768"/>
      <Unknown index="769"/>
      <Unknown index="770"/>
      <Unknown index="771"/>
      <Unknown index="772"/>
      <Unknown index="773"/>
      <Unknown index="774"/>
      <Unknown index="775"/>
      <Unknown index="776"/>
      <Unknown index="777"/>
      <Unknown index="778"/>
      <Unknown index="779"/>
      <Unknown index="780"/>
      <Unknown index="781"/>
      <Unknown index="782"/>
      <Unknown index="783"/>
      <Unknown index="784"/>
      <Unknown index="785"/>
      <Unknown index="786"/>
      <Unknown index="787"/>
      <Unknown index="788"/>
      <Unknown index="789"/>
      <Unknown index="790"/>
      <Unknown index="791"/>
      <Unknown index="792"/>
      <Unknown index="793"/>
      <Unknown index="794"/>
      <Unknown index="795"/>
      <Unknown index="796"/>
      <Unknown index="797"/>
      <Unknown index="798"/>
      <Unknown index="799"/>
      <Unknown index="800"/>
      <Unknown index="801"/>
      <Unknown index="802"/>
      <Unknown index="803"/>
      <Unknown index="804"/>
      <Unknown index="805"/>
      <Unknown index="806"/>
      <Unknown index="807"/>
      <Unknown index="808"/>
      <Unknown index="809"/>
      <Unknown index="810"/>
      <Unknown index="811"/>
      <Unknown index="812"/>
      <Unknown index="813"/>
      <Unknown index="814"/>
      <Unknown index="815"/>
      <Unknown index="816"/>
      <Unknown index="817"/>
      <Unknown index="818"/>
      <Unknown index="819"/>
      <Unknown index="820"/>
      <Unknown index="821"/>
      <Unknown index="822"/>
      <Unknown index="823"/>
      <Unknown index="824"/>
      <Unknown index="825"/>
      <Unknown index="826"/>
      <Unknown index="827"/>
      <Unknown index="828"/>
      <Unknown index="829"/>
      <Unknown index="830"/>
      <Unknown index="831"/>
      <Unknown index="832"/>
      <Unknown index="833"/>
      <Unknown index="834"/>
      <Unknown index="835"/>
      <Unknown index="836"/>
      <Unknown index="837"/>
      <Unknown index="838"/>
      <Unknown index="839"/>
      <Unknown index="840"/>
      <Unknown index="841"/>
      <Unknown index="842"/>
      <Unknown index="843"/>
      <Unknown index="844"/>
      <Unknown index="845"/>
      <Unknown index="846"/>
      <Unknown index="847"/>
      <Unknown index="848"/>
      <Unknown index="849"/>
      <Unknown index="850"/>
      <Unknown index="851"/>
      <Unknown index="852"/>
      <Unknown index="853"/>
      <Unknown index="854"/>
      <Unknown index="855"/>
      <Unknown index="856"/>
      <Unknown index="857"/>
      <Unknown index="858"/>
      <Unknown index="859"/>
      <Unknown index="860"/>
      <Unknown index="861"/>
      <Unknown index="862"/>
      <Unknown index="863"/>
      <Unknown index="864"/>
      <Unknown index="865"/>
      <Unknown index="866"/>
      <Unknown index="867"/>
      <Unknown index="868"/>
      <Unknown index="869"/>
      <Unknown index="870"/>
      <Unknown index="871"/>
      <Unknown index="872"/>
      <Unknown index="873"/>
      <Unknown index="874"/>
      <Unknown index="875"/>
      <Unknown index="876"/>
      <Unknown index="877"/>
      <Unknown index="878"/>
      <Unknown index="879"/>
      <Unknown index="880"/>
      <Unknown index="881"/>
      <Unknown index="882"/>
      <Unknown index="883"/>
      <Unknown index="884"/>
      <Unknown index="885"/>
      <Unknown index="886"/>
      <Unknown index="887"/>
      <Unknown index="888"/>
      <Unknown index="889"/>
      <Unknown index="890"/>
      <Unknown index="891"/>
      <Unknown index="892"/>
      <Unknown index="893"/>
      <Unknown index="894"/>
      <Unknown index="895"/>
      <Unknown index="896"/>
      <Unknown index="897"/>
      <Unknown index="898"/>
      <Unknown index="899"/>
      <Unknown index="900"/>
      <Unknown index="901"/>
      <Unknown index="902"/>
      <Unknown index="903"/>
      <Unknown index="904"/>
      <Unknown index="905"/>
      <Unknown index="906"/>
      <Unknown index="907"/>
      <Unknown index="908"/>
      <Unknown index="909"/>
      <Unknown index="910"/>
      <Unknown index="911"/>
      <Unknown index="912"/>
      <Unknown index="913"/>
      <Unknown index="914"/>
      <Unknown index="915"/>
      <Unknown index="916"/>
      <Unknown index="917"/>
      <Unknown index="918"/>
      <Unknown index="919"/>
      <Unknown index="920"/>
      <Unknown index="921"/>
      <Unknown index="922"/>
      <Unknown index="923"/>
      <Unknown index="924"/>
      <Unknown index="925"/>
      <Unknown index="926"/>
      <Unknown index="927"/>
      <Unknown index="928"/>
      <Unknown index="929"/>
      <Unknown index="930"/>
      <Unknown index="931"/>
      <Unknown index="932"/>
      <Unknown index="933"/>
      <Unknown index="934"/>
      <Unknown index="935"/>
      <Unknown index="936"/>
      <Unknown index="937"/>
      <Unknown index="938"/>
      <Unknown index="939"/>
      <Unknown index="940"/>
      <Unknown index="941"/>
      <Unknown index="942"/>
      <Unknown index="943"/>
      <Unknown index="944"/>
      <Unknown index="945"/>
      <Unknown index="946"/>
      <Unknown index="947"/>
      <Unknown index="948"/>
      <Unknown index="949"/>
      <Unknown index="950"/>
      <Unknown index="951"/>
      <Unknown index="952"/>
      <Unknown index="953"/>
      <Unknown index="954"/>
      <Unknown index="955"/>
      <Unknown index="956"/>
      <Unknown index="957"/>
      <Unknown index="958"/>
      <Unknown index="959"/>
      <Unknown index="960"/>
      <Unknown index="961"/>
      <Unknown index="962"/>
      <Unknown index="963"/>
      <Unknown index="964"/>
      <Unknown index="965"/>
      <Unknown index="966"/>
      <Unknown index="967"/>
      <Unknown index="968"/>
      <Unknown index="969"/>
      <Unknown index="970"/>
      <Unknown index="971"/>
      <Unknown index="972"/>
      <Unknown index="973"/>
      <Unknown index="974"/>
      <Unknown index="975"/>
      <Unknown index="976"/>
      <Unknown index="977"/>
      <Unknown index="978"/>
      <Unknown index="979"/>
      <Unknown index="980"/>
      <Unknown index="981"/>
      <Unknown index="982"/>
      <Unknown index="983"/>
      <Unknown index="984"/>
      <Unknown index="985"/>
      <Unknown index="986"/>
      <Unknown index="987"/>
      <Unknown index="988"/>
      <Unknown index="989"/>
      <Unknown index="990"/>
      <Unknown index="991"/>
      <Unknown index="992"/>
      <Unknown index="993"/>
      <Unknown index="994"/>
      <Unknown index="995"/>
      <Unknown index="996"/>
      <Unknown index="997"/>
      <Unknown index="998"/>
      <Unknown index="999"/>
      <Unknown index="1000"/>
      <Unknown index="1001"/>
      <Unknown index="1002"/>
      <Unknown index="1003"/>
      <Unknown index="1004"/>
      <Unknown index="1005"/>
      <Unknown index="1006"/>
      <Unknown index="1007"/>
      <Unknown index="1008"/>
      <Unknown index="1009"/>
      <Unknown index="1010"/>
      <Unknown index="1011"/>
      <Unknown index="1012"/>
      <Unknown index="1013"/>
      <Unknown index="1014"/>
      <Unknown index="1015"/>
      <Unknown index="1016"/>
      <Unknown index="1017"/>
      <Unknown index="1018"/>
      <Unknown index="1019"/>
      <Unknown index="1020"/>
      <Unknown index="1021"/>
      <Unknown index="1022"/>
      <Unknown index="1023"/>
      <Unknown index="1024"/>
      <Unknown index="1025"/>
      <Unknown index="1026"/>
      <Unknown index="1027"/>
      <Unknown index="1028"/>
      <Unknown index="1029"/>
      <Unknown index="1030"/>
      <Unknown index="1031"/>
      <Unknown index="1032"/>
      <Unknown index="1033"/>
      <Unknown index="1034"/>
      <Unknown index="1035"/>
      <Unknown index="1036"/>
      <Unknown index="1037"/>
      <Unknown index="1038"/>
      <Unknown index="1039"/>
      <Unknown index="1040"/>
      <Unknown index="1041"/>
      <Unknown index="1042"/>
      <Unknown index="1043"/>
      <Unknown index="1044"/>
      <Unknown index="1045"/>
      <Unknown index="1046"/>
      <Unknown index="1047"/>
      <Unknown index="1048"/>
      <Unknown index="1049"/>
      <Unknown index="1050"/>
      <Unknown index="1051"/>
      <Unknown index="1052"/>
      <Unknown index="1053"/>
      <Unknown index="1054"/>
      <Unknown index="1055"/>
      <Unknown index="1056"/>
      <Unknown index="1057"/>
      <Unknown index="1058"/>
      <Unknown index="1059"/>
      <Unknown index="1060"/>
      <Unknown index="1061"/>
      <Unknown index="1062"/>
      <Unknown index="1063"/>
      <Unknown index="1064"/>
      <Unknown index="1065"/>
      <Unknown index="1066"/>
      <Unknown index="1067"/>
      <Unknown index="1068"/>
      <Unknown index="1069"/>
      <Unknown index="1070"/>
      <Unknown index="1071"/>
      <Unknown index="1072"/>
      <Unknown index="1073"/>
      <Unknown index="1074"/>
      <Unknown index="1075"/>
      <Unknown index="1076"/>
      <Unknown index="1077"/>
      <Unknown index="1078"/>
      <Unknown index="1079"/>
      <Unknown index="1080"/>
      <Unknown index="1081"/>
      <Unknown index="1082"/>
      <Unknown index="1083"/>
      <Unknown index="1084"/>
      <Unknown index="1085"/>
      <Unknown index="1086"/>
      <Unknown index="1087"/>
      <Unknown index="1088"/>
      <Unknown index="1089"/>
      <Unknown index="1090"/>
      <Unknown index="1091"/>
      <Unknown index="1092"/>
      <Unknown index="1093"/>
      <Unknown index="1094"/>
      <Unknown index="1095"/>
      <Unknown index="1096"/>
      <Unknown index="1097"/>
      <Unknown index="1098"/>
      <Unknown index="1099"/>
      <Unknown index="1100"/>
      <Unknown index="1101"/>
      <Unknown index="1102"/>
      <Unknown index="1103"/>
      <Unknown index="1104"/>
      <Unknown index="1105"/>
      <Unknown index="1106"/>
      <Unknown index="1107"/>
      <Unknown index="1108"/>
      <Unknown index="1109"/>
      <Unknown index="1110"/>
      <Unknown index="1111"/>
      <Unknown index="1112"/>
      <Unknown index="1113"/>
      <Unknown index="1114"/>
      <Unknown index="1115"/>
      <Unknown index="1116"/>
      <Unknown index="1117"/>
      <Unknown index="1118"/>
      <Unknown index="1119"/>
      <Unknown index="1120"/>
      <Unknown index="1121"/>
      <Unknown index="1122"/>
      <Unknown index="1123"/>
      <Unknown index="1124"/>
      <Unknown index="1125"/>
      <Unknown index="1126"/>
      <Unknown index="1127"/>
      <Unknown index="1128"/>
      <Unknown index="1129"/>
      <Unknown index="1130"/>
      <Unknown index="1131"/>
      <Unknown index="1132"/>
      <Unknown index="1133"/>
      <Unknown index="1134"/>
      <Unknown index="1135"/>
      <Unknown index="1136"/>
      <Unknown index="1137"/>
      <Unknown index="1138"/>
      <Unknown index="1139"/>
      <Unknown index="1140"/>
      <Unknown index="1141"/>
      <Unknown index="1142"/>
      <Unknown index="1143"/>
      <Unknown index="1144"/>
      <Unknown index="1145"/>
      <Unknown index="1146"/>
      <Unknown index="1147"/>
      <Unknown index="1148"/>
      <Unknown index="1149"/>
      <Unknown index="1150"/>
      <Unknown index="1151"/>
      <Unknown index="1152"/>
      <Unknown index="1153"/>
      <Unknown index="1154"/>
      <Unknown index="1155"/>
      <Unknown index="1156"/>
      <Unknown index="1157"/>
      <Unknown index="1158"/>
      <Unknown index="1159"/>
      <Unknown index="1160"/>
      <Unknown index="1161"/>
      <Unknown index="1162"/>
      <Unknown index="1163"/>
      <Unknown index="1164"/>
      <Unknown index="1165"/>
      <Unknown index="1166"/>
      <Unknown index="1167"/>
      <Unknown index="1168"/>
      <Unknown index="1169"/>
      <Unknown index="1170"/>
      <Unknown index="1171"/>
      <Unknown index="1172"/>
      <Unknown index="1173"/>
      <Unknown index="1174"/>
      <Unknown index="1175"/>
      <Unknown index="1176"/>
      <Unknown index="1177"/>
      <Unknown index="1178"/>
      <Unknown index="1179"/>
      <Unknown index="1180"/>
      <Unknown index="1181"/>
      <Unknown index="1182"/>
      <Unknown index="1183"/>
      <Unknown index="1184"/>
      <Unknown index="1185"/>
      <Unknown index="1186"/>
      <Unknown index="1187"/>
      <Unknown index="1188"/>
      <Unknown index="1189"/>
      <Unknown index="1190"/>
      <Unknown index="1191"/>
      <Unknown index="1192"/>
      <Unknown index="1193"/>
      <Unknown index="1194"/>
      <Unknown index="1195"/>
      <Unknown index="1196"/>
      <Unknown index="1197"/>
      <Unknown index="1198"/>
      <Unknown index="1199"/>
      <Unknown index="1200"/>
      <Unknown index="1201"/>
      <Unknown index="1202"/>
      <Unknown index="1203"/>
      <Unknown index="1204"/>
      <Unknown index="1205"/>
      <Unknown index="1206"/>
      <Unknown index="1207"/>
      <Unknown index="1208"/>
      <Unknown index="1209"/>
      <Unknown index="1210"/>
      <Unknown index="1211"/>
      <Unknown index="1212"/>
      <Unknown index="1213"/>
      <Unknown index="1214"/>
      <Unknown index="1215"/>
      <Unknown index="1216"/>
      <Unknown index="1217"/>
      <Unknown index="1218"/>
      <Unknown index="1219"/>
      <Unknown index="1220"/>
      <Unknown index="1221"/>
      <Unknown index="1222"/>
      <Unknown index="1223"/>
      <Unknown index="1224"/>
      <Unknown index="1225"/>
      <Unknown index="1226"/>
      <Unknown index="1227"/>
      <Unknown index="1228"/>
      <Unknown index="1229"/>
      <Unknown index="1230"/>
      <Unknown index="1231"/>
      <Unknown index="1232"/>
      <Unknown index="1233"/>
      <Unknown index="1234"/>
      <Unknown index="1235"/>
      <Unknown index="1236"/>
      <Unknown index="1237"/>
      <Unknown index="1238"/>
      <Unknown index="1239"/>
      <Unknown index="1240"/>
      <Unknown index="1241"/>
      <Unknown index="1242"/>
      <Unknown index="1243"/>
      <Unknown index="1244"/>
      <Unknown index="1245"/>
      <Unknown index="1246"/>
      <Unknown index="1247"/>
      <Unknown index="1248"/>
      <Unknown index="1249"/>
      <Unknown index="1250"/>
      <Unknown index="1251"/>
      <Unknown index="1252"/>
      <Unknown index="1253"/>
      <Unknown index="1254"/>
      <Unknown index="1255"/>
      <Unknown index="1256"/>
      <Unknown index="1375"/>
      <Unknown index="1376"/>
      <Unknown index="1377"/>
      <Unknown index="1378"/>
      <Unknown index="1379"/>
      <Unknown index="1380"/>
      <Unknown index="1381"/>
      <Unknown index="1382"/>
      <Unknown index="1383"/>
      <Unknown index="1384"/>
      <Unknown index="1385"/>
      <Unknown index="1386"/>
      <Unknown index="1387"/>
      <Unknown index="1388"/>
      <Unknown index="1389"/>
      <Unknown index="1390"/>
      <Unknown index="1391"/>
      <Unknown index="1392"/>
      <Unknown index="1393"/>
      <Unknown index="1394"/>
      <Unknown index="1395"/>
      <Unknown index="1396"/>
      <Unknown index="1397"/>
      <Unknown index="1398"/>
      <Unknown index="1399"/>
      <Unknown index="1400"/>
      <Unknown index="1401"/>
      <Unknown index="1402"/>
      <Unknown index="1406"/>
      <Unknown index="1407"/>
      <Unknown index="1408"/>
      <Unknown index="1409"/>
      <Unknown index="1410"/>
      <Unknown index="1411"/>
      <Unknown index="1412"/>
      <Unknown index="1413"/>
      <Unknown index="1414"/>
      <Unknown index="1415"/>
      <Unknown index="1416"/>
      <Unknown index="1417"/>
      <Unknown index="1418"/>
      <Unknown index="1419"/>
      <Unknown index="1420"/>
      <Unknown index="1421"/>
      <Unknown index="1422"/>
      <Unknown index="1423"/>
      <Unknown index="1424"/>
      <Unknown index="1425"/>
      <Unknown index="1426"/>
      <Unknown index="1427"/>
      <Unknown index="1428"/>
      <Unknown index="1429"/>
      <Unknown index="1430"/>
      <Unknown index="1431"/>
      <Unknown index="1432"/>
      <Unknown index="1433"/>
      <Unknown index="1434"/>
      <Unknown index="1435"/>
      <Unknown index="1436"/>
      <Unknown index="1437"/>
      <Unknown index="1438"/>
      <Unknown index="1439"/>
      <Unknown index="1440"/>
      <Unknown index="1441"/>
      <Unknown index="1442"/>
      <Unknown index="1443"/>
      <Unknown index="1444"/>
      <Unknown index="1445"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
