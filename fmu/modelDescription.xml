<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Arm26" guid="{226339d1-54a3-946c-24f4-07e16c87ac1d}" description="Neuro-musculoskeletal arm of Stollenmaier, Ilg &amp; Haeufle (2020): 2 joints, 6 Hill-type muscles (Haeufle 2014), Hatze activation, via-ellipse paths (Hammer 2019)" generationTool="arm26 0.1.0" generationDateAndTime="2026-12-22T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Arm26" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true" canBeInstantiatedOnlyOncePerProcess="false" providesDirectionalDerivative="false" />
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit />
    </Unit>
    <Unit name="s">
      <BaseUnit s="1" />
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1" />
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1" />
      <DisplayUnit name="deg" factor="57.29577951308232" />
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1" />
      <DisplayUnit name="deg/s" factor="57.29577951308232" />
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1" />
    </Unit>
    <Unit name="m">
      <BaseUnit m="1" />
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1" />
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2" />
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2" />
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2" />
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1" />
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1" />
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2" />
    </Unit>
    <Unit name="mol/l">
      <BaseUnit m="-3" mol="1" factor="1000" />
    </Unit>
    <Unit name="l/mol">
      <BaseUnit m="3" mol="-1" factor="0.001" />
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="warnings: clamped stimulations and other accepted-but-odd input" />
    <Category name="logStatusError" description="errors: refused values, calls in the wrong state, integrator failures" />
    <Category name="logStatusFatal" description="fatal: a caught panic; the instance is unusable" />
    <Category name="logCalls" description="debug: every call with its arguments" />
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" tolerance="0.00001" stepSize="0.001" />
  <ModelVariables>
    <ScalarVariable name="Shoulder_Anteversion.u" valueReference="1" description="neural stimulation u; a value outside [0, 1] is clamped (paper eq. 1), with a warning at the first clamp of the variable in a run. Values set before fmi2ExitInitializationMode also set the initial state: gamma = u and the fibre length of the static equilibrium for u; values set later only drive the activation from there on" causality="input" variability="continuous">
      <Real unit="1" min="0" max="1" start="0.05" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.u" valueReference="2" description="neural stimulation u; a value outside [0, 1] is clamped (paper eq. 1), with a warning at the first clamp of the variable in a run. Values set before fmi2ExitInitializationMode also set the initial state: gamma = u and the fibre length of the static equilibrium for u; values set later only drive the activation from there on" causality="input" variability="continuous">
      <Real unit="1" min="0" max="1" start="0.05" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.u" valueReference="3" description="neural stimulation u; a value outside [0, 1] is clamped (paper eq. 1), with a warning at the first clamp of the variable in a run. Values set before fmi2ExitInitializationMode also set the initial state: gamma = u and the fibre length of the static equilibrium for u; values set later only drive the activation from there on" causality="input" variability="continuous">
      <Real unit="1" min="0" max="1" start="0.0581938922" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.u" valueReference="4" description="neural stimulation u; a value outside [0, 1] is clamped (paper eq. 1), with a warning at the first clamp of the variable in a run. Values set before fmi2ExitInitializationMode also set the initial state: gamma = u and the fibre length of the static equilibrium for u; values set later only drive the activation from there on" causality="input" variability="continuous">
      <Real unit="1" min="0" max="1" start="0.1" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.u" valueReference="5" description="neural stimulation u; a value outside [0, 1] is clamped (paper eq. 1), with a warning at the first clamp of the variable in a run. Values set before fmi2ExitInitializationMode also set the initial state: gamma = u and the fibre length of the static equilibrium for u; values set later only drive the activation from there on" causality="input" variability="continuous">
      <Real unit="1" min="0" max="1" start="0.1" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.u" valueReference="6" description="neural stimulation u; a value outside [0, 1] is clamped (paper eq. 1), with a warning at the first clamp of the variable in a run. Values set before fmi2ExitInitializationMode also set the initial state: gamma = u and the fibre length of the static equilibrium for u; values set later only drive the activation from there on" causality="input" variability="continuous">
      <Real unit="1" min="0" max="1" start="0.1" />
    </ScalarVariable>
    <ScalarVariable name="shoulder.external_torque" valueReference="7" description="external torque on the joint (perturbation, exoskeleton), flexion positive" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000" max="1000" start="0" />
    </ScalarVariable>
    <ScalarVariable name="elbow.external_torque" valueReference="8" description="external torque on the joint (perturbation, exoskeleton), flexion positive" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000" max="1000" start="0" />
    </ScalarVariable>
    <ScalarVariable name="shoulder.extra_damping" valueReference="9" description="extra viscous damping on the joint, torque -b*velocity" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-100" max="100" start="0" />
    </ScalarVariable>
    <ScalarVariable name="elbow.extra_damping" valueReference="10" description="extra viscous damping on the joint, torque -b*velocity" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="-100" max="100" start="0" />
    </ScalarVariable>
    <ScalarVariable name="shoulder.extra_inertia" valueReference="11" description="extra rotational inertia carried by the distal segment (total must stay positive)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-10" max="10" start="0" />
    </ScalarVariable>
    <ScalarVariable name="elbow.extra_inertia" valueReference="12" description="extra rotational inertia carried by the distal segment (total must stay positive)" causality="input" variability="continuous">
      <Real unit="kg.m2" min="-10" max="10" start="0" />
    </ScalarVariable>
    <ScalarVariable name="shoulder.angle" valueReference="100" description="joint angle, flexion (anteversion) positive" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" />
    </ScalarVariable>
    <ScalarVariable name="elbow.angle" valueReference="101" description="joint angle, flexion (anteversion) positive" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" />
    </ScalarVariable>
    <ScalarVariable name="shoulder.velocity" valueReference="102" description="joint angular velocity" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" />
    </ScalarVariable>
    <ScalarVariable name="elbow.velocity" valueReference="103" description="joint angular velocity" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" />
    </ScalarVariable>
    <ScalarVariable name="shoulder.acceleration" valueReference="104" description="joint angular acceleration" causality="output" variability="continuous">
      <Real unit="rad/s2" />
    </ScalarVariable>
    <ScalarVariable name="elbow.acceleration" valueReference="105" description="joint angular acceleration" causality="output" variability="continuous">
      <Real unit="rad/s2" />
    </ScalarVariable>
    <ScalarVariable name="shoulder.muscle_torque" valueReference="106" description="net torque of all muscles on the joint, flexion positive" causality="output" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable name="elbow.muscle_torque" valueReference="107" description="net torque of all muscles on the joint, flexion positive" causality="output" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable name="shoulder.constraint_force_x" valueReference="108" description="joint constraint force on the distal segment, world x (anterior)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="elbow.constraint_force_x" valueReference="109" description="joint constraint force on the distal segment, world x (anterior)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="shoulder.constraint_force_z" valueReference="110" description="joint constraint force on the distal segment, world z (superior)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="elbow.constraint_force_z" valueReference="111" description="joint constraint force on the distal segment, world z (superior)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="shoulder.constraint_force" valueReference="112" description="magnitude of the joint constraint force" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="elbow.constraint_force" valueReference="113" description="magnitude of the joint constraint force" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="shoulder.position_x" valueReference="114" description="joint centre, world x (anterior; the shoulder is fixed)" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="elbow.position_x" valueReference="115" description="joint centre, world x (anterior; the shoulder is fixed)" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="shoulder.position_z" valueReference="116" description="joint centre, world z (superior)" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="elbow.position_z" valueReference="117" description="joint centre, world z (superior)" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="wrist.position_x" valueReference="118" description="the wrist (the forearm&apos;s distal end), world x" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="wrist.position_z" valueReference="119" description="the wrist, world z" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.u_seen" valueReference="1000" description="stimulation after clamping to [0, 1] (paper eq. 1)" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.gamma" valueReference="1001" description="Hatze gamma (relative free Ca2+ concentration)" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.activation" valueReference="1002" description="activity q that drives the CE" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.l_CE" valueReference="1003" description="contractile element length" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.v_CE" valueReference="1004" description="contractile element velocity (negative: shortening)" causality="output" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.l_MTU" valueReference="1005" description="muscle-tendon unit length along the via-ellipse path" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.v_MTU" valueReference="1006" description="muscle-tendon unit lengthening velocity" causality="output" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.F_MTU" valueReference="1007" description="muscle-tendon unit force" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.F_CE" valueReference="1008" description="contractile element force" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.F_PEE" valueReference="1009" description="parallel elastic element force" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.F_SEE" valueReference="1010" description="serial elastic element force" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.F_SDE" valueReference="1011" description="serial damping element force" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.F_isom" valueReference="1012" description="isometric force-length factor" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.moment_arm_shoulder" valueReference="1013" description="moment arm about the shoulder, positive = anteverting" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.moment_arm_elbow" valueReference="1014" description="moment arm about the elbow, positive = flexing" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.origin_x" valueReference="1030" description="path origin, world x (anterior)" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.origin_z" valueReference="1031" description="path origin, world z (superior)" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.ellipse1.point_x" valueReference="1032" description="where the path passes via-ellipse 1, world x" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.ellipse1.point_z" valueReference="1033" description="where the path passes via-ellipse 1, world z" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.ellipse2.point_x" valueReference="1034" description="where the path passes via-ellipse 2, world x" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.ellipse2.point_z" valueReference="1035" description="where the path passes via-ellipse 2, world z" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.insertion_x" valueReference="1036" description="path insertion, world x" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.insertion_z" valueReference="1037" description="path insertion, world z" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.ellipse1.contact_force_x" valueReference="1015" description="muscle-bone contact force at via-ellipse 1, world x component (0 when the ellipse is inactive)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.ellipse1.contact_force_z" valueReference="1016" description="muscle-bone contact force at via-ellipse 1, world z component (0 when the ellipse is inactive)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.ellipse1.contact_force" valueReference="1017" description="muscle-bone contact force at via-ellipse 1, magnitude (0 when the ellipse is inactive)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.ellipse2.contact_force_x" valueReference="1018" description="muscle-bone contact force at via-ellipse 2, world x component (0 when the ellipse is inactive)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.ellipse2.contact_force_z" valueReference="1019" description="muscle-bone contact force at via-ellipse 2, world z component (0 when the ellipse is inactive)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.ellipse2.contact_force" valueReference="1020" description="muscle-bone contact force at via-ellipse 2, magnitude (0 when the ellipse is inactive)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.u_seen" valueReference="1100" description="stimulation after clamping to [0, 1] (paper eq. 1)" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.gamma" valueReference="1101" description="Hatze gamma (relative free Ca2+ concentration)" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.activation" valueReference="1102" description="activity q that drives the CE" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.l_CE" valueReference="1103" description="contractile element length" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.v_CE" valueReference="1104" description="contractile element velocity (negative: shortening)" causality="output" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.l_MTU" valueReference="1105" description="muscle-tendon unit length along the via-ellipse path" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.v_MTU" valueReference="1106" description="muscle-tendon unit lengthening velocity" causality="output" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.F_MTU" valueReference="1107" description="muscle-tendon unit force" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.F_CE" valueReference="1108" description="contractile element force" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.F_PEE" valueReference="1109" description="parallel elastic element force" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.F_SEE" valueReference="1110" description="serial elastic element force" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.F_SDE" valueReference="1111" description="serial damping element force" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.F_isom" valueReference="1112" description="isometric force-length factor" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.moment_arm_shoulder" valueReference="1113" description="moment arm about the shoulder, positive = anteverting" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.moment_arm_elbow" valueReference="1114" description="moment arm about the elbow, positive = flexing" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.origin_x" valueReference="1130" description="path origin, world x (anterior)" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.origin_z" valueReference="1131" description="path origin, world z (superior)" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.ellipse1.point_x" valueReference="1132" description="where the path passes via-ellipse 1, world x" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.ellipse1.point_z" valueReference="1133" description="where the path passes via-ellipse 1, world z" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.ellipse2.point_x" valueReference="1134" description="where the path passes via-ellipse 2, world x" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.ellipse2.point_z" valueReference="1135" description="where the path passes via-ellipse 2, world z" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.insertion_x" valueReference="1136" description="path insertion, world x" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.insertion_z" valueReference="1137" description="path insertion, world z" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.ellipse1.contact_force_x" valueReference="1115" description="muscle-bone contact force at via-ellipse 1, world x component (0 when the ellipse is inactive)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.ellipse1.contact_force_z" valueReference="1116" description="muscle-bone contact force at via-ellipse 1, world z component (0 when the ellipse is inactive)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.ellipse1.contact_force" valueReference="1117" description="muscle-bone contact force at via-ellipse 1, magnitude (0 when the ellipse is inactive)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.ellipse2.contact_force_x" valueReference="1118" description="muscle-bone contact force at via-ellipse 2, world x component (0 when the ellipse is inactive)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.ellipse2.contact_force_z" valueReference="1119" description="muscle-bone contact force at via-ellipse 2, world z component (0 when the ellipse is inactive)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.ellipse2.contact_force" valueReference="1120" description="muscle-bone contact force at via-ellipse 2, magnitude (0 when the ellipse is inactive)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.u_seen" valueReference="1200" description="stimulation after clamping to [0, 1] (paper eq. 1)" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.gamma" valueReference="1201" description="Hatze gamma (relative free Ca2+ concentration)" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.activation" valueReference="1202" description="activity q that drives the CE" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.l_CE" valueReference="1203" description="contractile element length" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.v_CE" valueReference="1204" description="contractile element velocity (negative: shortening)" causality="output" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.l_MTU" valueReference="1205" description="muscle-tendon unit length along the via-ellipse path" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.v_MTU" valueReference="1206" description="muscle-tendon unit lengthening velocity" causality="output" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.F_MTU" valueReference="1207" description="muscle-tendon unit force" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.F_CE" valueReference="1208" description="contractile element force" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.F_PEE" valueReference="1209" description="parallel elastic element force" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.F_SEE" valueReference="1210" description="serial elastic element force" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.F_SDE" valueReference="1211" description="serial damping element force" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.F_isom" valueReference="1212" description="isometric force-length factor" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.moment_arm_shoulder" valueReference="1213" description="moment arm about the shoulder, positive = anteverting" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.moment_arm_elbow" valueReference="1214" description="moment arm about the elbow, positive = flexing" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.origin_x" valueReference="1230" description="path origin, world x (anterior)" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.origin_z" valueReference="1231" description="path origin, world z (superior)" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.ellipse1.point_x" valueReference="1232" description="where the path passes via-ellipse 1, world x" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.ellipse1.point_z" valueReference="1233" description="where the path passes via-ellipse 1, world z" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.ellipse2.point_x" valueReference="1234" description="where the path passes via-ellipse 2, world x" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.ellipse2.point_z" valueReference="1235" description="where the path passes via-ellipse 2, world z" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.insertion_x" valueReference="1236" description="path insertion, world x" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.insertion_z" valueReference="1237" description="path insertion, world z" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.ellipse1.contact_force_x" valueReference="1215" description="muscle-bone contact force at via-ellipse 1, world x component (0 when the ellipse is inactive)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.ellipse1.contact_force_z" valueReference="1216" description="muscle-bone contact force at via-ellipse 1, world z component (0 when the ellipse is inactive)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.ellipse1.contact_force" valueReference="1217" description="muscle-bone contact force at via-ellipse 1, magnitude (0 when the ellipse is inactive)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.ellipse2.contact_force_x" valueReference="1218" description="muscle-bone contact force at via-ellipse 2, world x component (0 when the ellipse is inactive)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.ellipse2.contact_force_z" valueReference="1219" description="muscle-bone contact force at via-ellipse 2, world z component (0 when the ellipse is inactive)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.ellipse2.contact_force" valueReference="1220" description="muscle-bone contact force at via-ellipse 2, magnitude (0 when the ellipse is inactive)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.u_seen" valueReference="1300" description="stimulation after clamping to [0, 1] (paper eq. 1)" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.gamma" valueReference="1301" description="Hatze gamma (relative free Ca2+ concentration)" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.activation" valueReference="1302" description="activity q that drives the CE" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.l_CE" valueReference="1303" description="contractile element length" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.v_CE" valueReference="1304" description="contractile element velocity (negative: shortening)" causality="output" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.l_MTU" valueReference="1305" description="muscle-tendon unit length along the via-ellipse path" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.v_MTU" valueReference="1306" description="muscle-tendon unit lengthening velocity" causality="output" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.F_MTU" valueReference="1307" description="muscle-tendon unit force" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.F_CE" valueReference="1308" description="contractile element force" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.F_PEE" valueReference="1309" description="parallel elastic element force" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.F_SEE" valueReference="1310" description="serial elastic element force" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.F_SDE" valueReference="1311" description="serial damping element force" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.F_isom" valueReference="1312" description="isometric force-length factor" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.moment_arm_shoulder" valueReference="1313" description="moment arm about the shoulder, positive = anteverting" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.moment_arm_elbow" valueReference="1314" description="moment arm about the elbow, positive = flexing" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.origin_x" valueReference="1330" description="path origin, world x (anterior)" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.origin_z" valueReference="1331" description="path origin, world z (superior)" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.ellipse1.point_x" valueReference="1332" description="where the path passes via-ellipse 1, world x" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.ellipse1.point_z" valueReference="1333" description="where the path passes via-ellipse 1, world z" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.ellipse2.point_x" valueReference="1334" description="where the path passes via-ellipse 2, world x" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.ellipse2.point_z" valueReference="1335" description="where the path passes via-ellipse 2, world z" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.insertion_x" valueReference="1336" description="path insertion, world x" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.insertion_z" valueReference="1337" description="path insertion, world z" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.ellipse1.contact_force_x" valueReference="1315" description="muscle-bone contact force at via-ellipse 1, world x component (0 when the ellipse is inactive)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.ellipse1.contact_force_z" valueReference="1316" description="muscle-bone contact force at via-ellipse 1, world z component (0 when the ellipse is inactive)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.ellipse1.contact_force" valueReference="1317" description="muscle-bone contact force at via-ellipse 1, magnitude (0 when the ellipse is inactive)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.ellipse2.contact_force_x" valueReference="1318" description="muscle-bone contact force at via-ellipse 2, world x component (0 when the ellipse is inactive)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.ellipse2.contact_force_z" valueReference="1319" description="muscle-bone contact force at via-ellipse 2, world z component (0 when the ellipse is inactive)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.ellipse2.contact_force" valueReference="1320" description="muscle-bone contact force at via-ellipse 2, magnitude (0 when the ellipse is inactive)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.u_seen" valueReference="1400" description="stimulation after clamping to [0, 1] (paper eq. 1)" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.gamma" valueReference="1401" description="Hatze gamma (relative free Ca2+ concentration)" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.activation" valueReference="1402" description="activity q that drives the CE" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.l_CE" valueReference="1403" description="contractile element length" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.v_CE" valueReference="1404" description="contractile element velocity (negative: shortening)" causality="output" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.l_MTU" valueReference="1405" description="muscle-tendon unit length along the via-ellipse path" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.v_MTU" valueReference="1406" description="muscle-tendon unit lengthening velocity" causality="output" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.F_MTU" valueReference="1407" description="muscle-tendon unit force" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.F_CE" valueReference="1408" description="contractile element force" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.F_PEE" valueReference="1409" description="parallel elastic element force" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.F_SEE" valueReference="1410" description="serial elastic element force" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.F_SDE" valueReference="1411" description="serial damping element force" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.F_isom" valueReference="1412" description="isometric force-length factor" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.moment_arm_shoulder" valueReference="1413" description="moment arm about the shoulder, positive = anteverting" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.moment_arm_elbow" valueReference="1414" description="moment arm about the elbow, positive = flexing" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.origin_x" valueReference="1430" description="path origin, world x (anterior)" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.origin_z" valueReference="1431" description="path origin, world z (superior)" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.ellipse1.point_x" valueReference="1432" description="where the path passes via-ellipse 1, world x" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.ellipse1.point_z" valueReference="1433" description="where the path passes via-ellipse 1, world z" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.ellipse2.point_x" valueReference="1434" description="where the path passes via-ellipse 2, world x" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.ellipse2.point_z" valueReference="1435" description="where the path passes via-ellipse 2, world z" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.insertion_x" valueReference="1436" description="path insertion, world x" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.insertion_z" valueReference="1437" description="path insertion, world z" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.ellipse1.contact_force_x" valueReference="1415" description="muscle-bone contact force at via-ellipse 1, world x component (0 when the ellipse is inactive)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.ellipse1.contact_force_z" valueReference="1416" description="muscle-bone contact force at via-ellipse 1, world z component (0 when the ellipse is inactive)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.ellipse1.contact_force" valueReference="1417" description="muscle-bone contact force at via-ellipse 1, magnitude (0 when the ellipse is inactive)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.ellipse2.contact_force_x" valueReference="1418" description="muscle-bone contact force at via-ellipse 2, world x component (0 when the ellipse is inactive)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.ellipse2.contact_force_z" valueReference="1419" description="muscle-bone contact force at via-ellipse 2, world z component (0 when the ellipse is inactive)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.ellipse2.contact_force" valueReference="1420" description="muscle-bone contact force at via-ellipse 2, magnitude (0 when the ellipse is inactive)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.u_seen" valueReference="1500" description="stimulation after clamping to [0, 1] (paper eq. 1)" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.gamma" valueReference="1501" description="Hatze gamma (relative free Ca2+ concentration)" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.activation" valueReference="1502" description="activity q that drives the CE" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.l_CE" valueReference="1503" description="contractile element length" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.v_CE" valueReference="1504" description="contractile element velocity (negative: shortening)" causality="output" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.l_MTU" valueReference="1505" description="muscle-tendon unit length along the via-ellipse path" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.v_MTU" valueReference="1506" description="muscle-tendon unit lengthening velocity" causality="output" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.F_MTU" valueReference="1507" description="muscle-tendon unit force" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.F_CE" valueReference="1508" description="contractile element force" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.F_PEE" valueReference="1509" description="parallel elastic element force" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.F_SEE" valueReference="1510" description="serial elastic element force" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.F_SDE" valueReference="1511" description="serial damping element force" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.F_isom" valueReference="1512" description="isometric force-length factor" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.moment_arm_shoulder" valueReference="1513" description="moment arm about the shoulder, positive = anteverting" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.moment_arm_elbow" valueReference="1514" description="moment arm about the elbow, positive = flexing" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.origin_x" valueReference="1530" description="path origin, world x (anterior)" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.origin_z" valueReference="1531" description="path origin, world z (superior)" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.ellipse1.point_x" valueReference="1532" description="where the path passes via-ellipse 1, world x" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.ellipse1.point_z" valueReference="1533" description="where the path passes via-ellipse 1, world z" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.ellipse2.point_x" valueReference="1534" description="where the path passes via-ellipse 2, world x" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.ellipse2.point_z" valueReference="1535" description="where the path passes via-ellipse 2, world z" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.insertion_x" valueReference="1536" description="path insertion, world x" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.insertion_z" valueReference="1537" description="path insertion, world z" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.ellipse1.contact_force_x" valueReference="1515" description="muscle-bone contact force at via-ellipse 1, world x component (0 when the ellipse is inactive)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.ellipse1.contact_force_z" valueReference="1516" description="muscle-bone contact force at via-ellipse 1, world z component (0 when the ellipse is inactive)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.ellipse1.contact_force" valueReference="1517" description="muscle-bone contact force at via-ellipse 1, magnitude (0 when the ellipse is inactive)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.ellipse2.contact_force_x" valueReference="1518" description="muscle-bone contact force at via-ellipse 2, world x component (0 when the ellipse is inactive)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.ellipse2.contact_force_z" valueReference="1519" description="muscle-bone contact force at via-ellipse 2, world z component (0 when the ellipse is inactive)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.ellipse2.contact_force" valueReference="1520" description="muscle-bone contact force at via-ellipse 2, magnitude (0 when the ellipse is inactive)" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="shoulder.locked" valueReference="5000" description="lock the shoulder at shoulder.locked_angle (the paper&apos;s experiments)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true" />
    </ScalarVariable>
    <ScalarVariable name="gravity" valueReference="5001" description="apply gravity along -z (false: horizontal plane)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false" />
    </ScalarVariable>
    <ScalarVariable name="muscles_active" valueReference="5002" description="muscles produce force (false: the torque-driven comparison model)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true" />
    </ScalarVariable>
    <ScalarVariable name="shoulder.locked_angle" valueReference="5010" description="shoulder anteversion angle when locked (paper: 30 deg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.5235987755982988" />
    </ScalarVariable>
    <ScalarVariable name="tolerance" valueReference="5011" description="relative tolerance of the integrator (absolute: 1e-3 of it); reads back the tolerance in use: fmi2SetupExperiment&apos;s, clamped into this range with a warning, unless set later" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.000000000001" max="0.01" start="0.00001" />
    </ScalarVariable>
    <ScalarVariable name="gravity_acceleration" valueReference="5016" description="gravitational acceleration" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" max="100" start="9.80665" />
    </ScalarVariable>
    <ScalarVariable name="shoulder.initial_angle" valueReference="5012" description="initial shoulder angle (ignored when locked)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.5235987755982988" />
    </ScalarVariable>
    <ScalarVariable name="elbow.initial_angle" valueReference="5013" description="initial elbow flexion angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="1.0471975511965976" />
    </ScalarVariable>
    <ScalarVariable name="shoulder.initial_velocity" valueReference="5014" description="initial shoulder velocity (ignored when locked)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="-100" max="100" start="0" />
    </ScalarVariable>
    <ScalarVariable name="elbow.initial_velocity" valueReference="5015" description="initial elbow velocity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="-100" max="100" start="0" />
    </ScalarVariable>
    <ScalarVariable name="shoulder.damping" valueReference="5017" description="passive viscous shoulder damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-100" max="100" start="0" />
    </ScalarVariable>
    <ScalarVariable name="elbow.damping" valueReference="5018" description="passive viscous elbow damping (e.g. the exoskeleton&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-100" max="100" start="0" />
    </ScalarVariable>
    <ScalarVariable name="upper_arm.added_inertia" valueReference="5019" description="rotational inertia added to the upper arm (exoskeleton)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-10" max="10" start="0" />
    </ScalarVariable>
    <ScalarVariable name="forearm.added_inertia" valueReference="5020" description="rotational inertia added to the forearm (exoskeleton, Bhanpuri 2014)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-10" max="10" start="0" />
    </ScalarVariable>
    <ScalarVariable name="upper_arm.mass" valueReference="5030" description="upper_arm mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" max="100" start="2.1" />
    </ScalarVariable>
    <ScalarVariable name="upper_arm.com" valueReference="5031" description="upper_arm distance of the CoM from the proximal joint" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="2" start="0.146" />
    </ScalarVariable>
    <ScalarVariable name="upper_arm.length" valueReference="5032" description="upper_arm joint-to-joint length (forearm: to the wrist)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="2" start="0.335" />
    </ScalarVariable>
    <ScalarVariable name="upper_arm.inertia" valueReference="5033" description="upper_arm moment of inertia about the CoM" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.000001" max="10" start="0.024" />
    </ScalarVariable>
    <ScalarVariable name="forearm.mass" valueReference="5040" description="forearm mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" max="100" start="1.65" />
    </ScalarVariable>
    <ScalarVariable name="forearm.com" valueReference="5041" description="forearm distance of the CoM from the proximal joint" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="2" start="0.179" />
    </ScalarVariable>
    <ScalarVariable name="forearm.length" valueReference="5042" description="forearm joint-to-joint length (forearm: to the wrist)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="2" start="0.263" />
    </ScalarVariable>
    <ScalarVariable name="forearm.inertia" valueReference="5043" description="forearm moment of inertia about the CoM" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.000001" max="10" start="0.025" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.F_max" valueReference="6000" description="Shoulder_Anteversion: maximum isometric CE force" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="1" max="100000" start="838" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.l_CE_opt" valueReference="6001" description="Shoulder_Anteversion: optimal CE length" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="1" start="0.134" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.delta_W_des" valueReference="6002" description="Shoulder_Anteversion: width of the descending force-length limb" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.01" max="10" start="0.45" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.delta_W_asc" valueReference="6003" description="Shoulder_Anteversion: width of the ascending force-length limb" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.01" max="10" start="0.45" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.nu_CE_des" valueReference="6004" description="Shoulder_Anteversion: exponent of the descending limb" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="10" start="1.5" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.nu_CE_asc" valueReference="6005" description="Shoulder_Anteversion: exponent of the ascending limb" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="10" start="3" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.A_rel0" valueReference="6006" description="Shoulder_Anteversion: Hill constant A_rel,0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.001" max="10" start="0.2" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.B_rel0" valueReference="6007" description="Shoulder_Anteversion: Hill constant B_rel,0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.001" max="100" start="2" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.S_e" valueReference="6008" description="Shoulder_Anteversion: eccentric/concentric slope ratio at v = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="100" start="2" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.F_e" valueReference="6009" description="Shoulder_Anteversion: eccentric force asymptote factor" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1" max="10" start="1.5" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.L_PEE0" valueReference="6010" description="Shoulder_Anteversion: PEE rest length relative to l_CE_opt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="10" start="0.95" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.nu_PEE" valueReference="6011" description="Shoulder_Anteversion: PEE exponent" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="10" start="2.5" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.F_PEE_rel" valueReference="6012" description="Shoulder_Anteversion: PEE force at (1 + delta_W_des) l_CE_opt, relative to F_max" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="100" start="2" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.l_SEE0" valueReference="6013" description="Shoulder_Anteversion: SEE rest length" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="1" start="0.039" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.delta_U_SEE_nll" valueReference="6014" description="Shoulder_Anteversion: relative SEE stretch at the end of the toe region" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0001" max="1" start="0.0425" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.delta_U_SEE_l" valueReference="6015" description="Shoulder_Anteversion: relative SEE stretch of the linear region" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0001" max="1" start="0.017" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.delta_F_SEE0" valueReference="6016" description="Shoulder_Anteversion: SEE force at the end of the toe region" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.01" max="100000" start="335.20000000000005" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.D_SE" valueReference="6017" description="Shoulder_Anteversion: SDE damping scale" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="10" start="0.3" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.R_SE" valueReference="6018" description="Shoulder_Anteversion: SDE offset" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.01" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.hatze_m" valueReference="6050" description="Shoulder_Anteversion: Hatze rate constant m" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.1" max="100" start="11.3" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.hatze_c" valueReference="6051" description="Shoulder_Anteversion: Hatze constant c" causality="parameter" variability="fixed" initial="exact">
      <Real unit="mol/l" min="0.0000001" max="0.01" start="0.000137" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.hatze_eta" valueReference="6052" description="Shoulder_Anteversion: Hatze constant eta" causality="parameter" variability="fixed" initial="exact">
      <Real unit="l/mol" min="100" max="10000000" start="52700" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.hatze_k" valueReference="6053" description="Shoulder_Anteversion: Hatze length constant k" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1" max="10" start="2.9" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.q0" valueReference="6054" description="Shoulder_Anteversion: minimum activity q0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0001" max="0.5" start="0.005" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.hatze_nu" valueReference="6055" description="Shoulder_Anteversion: Hatze exponent nu" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="10" start="3" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.F_max" valueReference="6100" description="Shoulder_Retroversion: maximum isometric CE force" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="1" max="100000" start="1207" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.l_CE_opt" valueReference="6101" description="Shoulder_Retroversion: optimal CE length" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="1" start="0.14" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.delta_W_des" valueReference="6102" description="Shoulder_Retroversion: width of the descending force-length limb" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.01" max="10" start="0.45" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.delta_W_asc" valueReference="6103" description="Shoulder_Retroversion: width of the ascending force-length limb" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.01" max="10" start="0.45" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.nu_CE_des" valueReference="6104" description="Shoulder_Retroversion: exponent of the descending limb" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="10" start="1.5" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.nu_CE_asc" valueReference="6105" description="Shoulder_Retroversion: exponent of the ascending limb" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="10" start="3" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.A_rel0" valueReference="6106" description="Shoulder_Retroversion: Hill constant A_rel,0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.001" max="10" start="0.2" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.B_rel0" valueReference="6107" description="Shoulder_Retroversion: Hill constant B_rel,0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.001" max="100" start="2" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.S_e" valueReference="6108" description="Shoulder_Retroversion: eccentric/concentric slope ratio at v = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="100" start="2" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.F_e" valueReference="6109" description="Shoulder_Retroversion: eccentric force asymptote factor" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1" max="10" start="1.5" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.L_PEE0" valueReference="6110" description="Shoulder_Retroversion: PEE rest length relative to l_CE_opt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="10" start="0.95" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.nu_PEE" valueReference="6111" description="Shoulder_Retroversion: PEE exponent" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="10" start="2.5" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.F_PEE_rel" valueReference="6112" description="Shoulder_Retroversion: PEE force at (1 + delta_W_des) l_CE_opt, relative to F_max" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="100" start="2" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.l_SEE0" valueReference="6113" description="Shoulder_Retroversion: SEE rest length" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="1" start="0.066" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.delta_U_SEE_nll" valueReference="6114" description="Shoulder_Retroversion: relative SEE stretch at the end of the toe region" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0001" max="1" start="0.0425" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.delta_U_SEE_l" valueReference="6115" description="Shoulder_Retroversion: relative SEE stretch of the linear region" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0001" max="1" start="0.017" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.delta_F_SEE0" valueReference="6116" description="Shoulder_Retroversion: SEE force at the end of the toe region" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.01" max="100000" start="482.8" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.D_SE" valueReference="6117" description="Shoulder_Retroversion: SDE damping scale" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="10" start="0.3" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.R_SE" valueReference="6118" description="Shoulder_Retroversion: SDE offset" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.01" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.hatze_m" valueReference="6150" description="Shoulder_Retroversion: Hatze rate constant m" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.1" max="100" start="11.3" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.hatze_c" valueReference="6151" description="Shoulder_Retroversion: Hatze constant c" causality="parameter" variability="fixed" initial="exact">
      <Real unit="mol/l" min="0.0000001" max="0.01" start="0.000137" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.hatze_eta" valueReference="6152" description="Shoulder_Retroversion: Hatze constant eta" causality="parameter" variability="fixed" initial="exact">
      <Real unit="l/mol" min="100" max="10000000" start="52700" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.hatze_k" valueReference="6153" description="Shoulder_Retroversion: Hatze length constant k" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1" max="10" start="2.9" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.q0" valueReference="6154" description="Shoulder_Retroversion: minimum activity q0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0001" max="0.5" start="0.005" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.hatze_nu" valueReference="6155" description="Shoulder_Retroversion: Hatze exponent nu" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="10" start="3" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.F_max" valueReference="6200" description="Elbow_flexor: maximum isometric CE force" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="1" max="100000" start="1420" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.l_CE_opt" valueReference="6201" description="Elbow_flexor: optimal CE length" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="1" start="0.092" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.delta_W_des" valueReference="6202" description="Elbow_flexor: width of the descending force-length limb" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.01" max="10" start="0.45" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.delta_W_asc" valueReference="6203" description="Elbow_flexor: width of the ascending force-length limb" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.01" max="10" start="0.45" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.nu_CE_des" valueReference="6204" description="Elbow_flexor: exponent of the descending limb" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="10" start="1.5" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.nu_CE_asc" valueReference="6205" description="Elbow_flexor: exponent of the ascending limb" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="10" start="3" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.A_rel0" valueReference="6206" description="Elbow_flexor: Hill constant A_rel,0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.001" max="10" start="0.2" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.B_rel0" valueReference="6207" description="Elbow_flexor: Hill constant B_rel,0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.001" max="100" start="2" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.S_e" valueReference="6208" description="Elbow_flexor: eccentric/concentric slope ratio at v = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="100" start="2" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.F_e" valueReference="6209" description="Elbow_flexor: eccentric force asymptote factor" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1" max="10" start="1.5" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.L_PEE0" valueReference="6210" description="Elbow_flexor: PEE rest length relative to l_CE_opt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="10" start="0.95" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.nu_PEE" valueReference="6211" description="Elbow_flexor: PEE exponent" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="10" start="2.5" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.F_PEE_rel" valueReference="6212" description="Elbow_flexor: PEE force at (1 + delta_W_des) l_CE_opt, relative to F_max" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="100" start="2" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.l_SEE0" valueReference="6213" description="Elbow_flexor: SEE rest length" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="1" start="0.182" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.delta_U_SEE_nll" valueReference="6214" description="Elbow_flexor: relative SEE stretch at the end of the toe region" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0001" max="1" start="0.0425" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.delta_U_SEE_l" valueReference="6215" description="Elbow_flexor: relative SEE stretch of the linear region" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0001" max="1" start="0.017" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.delta_F_SEE0" valueReference="6216" description="Elbow_flexor: SEE force at the end of the toe region" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.01" max="100000" start="568" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.D_SE" valueReference="6217" description="Elbow_flexor: SDE damping scale" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="10" start="0.3" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.R_SE" valueReference="6218" description="Elbow_flexor: SDE offset" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.01" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.hatze_m" valueReference="6250" description="Elbow_flexor: Hatze rate constant m" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.1" max="100" start="11.3" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.hatze_c" valueReference="6251" description="Elbow_flexor: Hatze constant c" causality="parameter" variability="fixed" initial="exact">
      <Real unit="mol/l" min="0.0000001" max="0.01" start="0.000137" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.hatze_eta" valueReference="6252" description="Elbow_flexor: Hatze constant eta" causality="parameter" variability="fixed" initial="exact">
      <Real unit="l/mol" min="100" max="10000000" start="52700" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.hatze_k" valueReference="6253" description="Elbow_flexor: Hatze length constant k" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1" max="10" start="2.9" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.q0" valueReference="6254" description="Elbow_flexor: minimum activity q0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0001" max="0.5" start="0.005" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.hatze_nu" valueReference="6255" description="Elbow_flexor: Hatze exponent nu" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="10" start="3" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.F_max" valueReference="6300" description="Elbow_extensor: maximum isometric CE force" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="1" max="100000" start="1550" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.l_CE_opt" valueReference="6301" description="Elbow_extensor: optimal CE length" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="1" start="0.093" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.delta_W_des" valueReference="6302" description="Elbow_extensor: width of the descending force-length limb" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.01" max="10" start="0.45" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.delta_W_asc" valueReference="6303" description="Elbow_extensor: width of the ascending force-length limb" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.01" max="10" start="0.45" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.nu_CE_des" valueReference="6304" description="Elbow_extensor: exponent of the descending limb" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="10" start="1.5" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.nu_CE_asc" valueReference="6305" description="Elbow_extensor: exponent of the ascending limb" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="10" start="3" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.A_rel0" valueReference="6306" description="Elbow_extensor: Hill constant A_rel,0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.001" max="10" start="0.2" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.B_rel0" valueReference="6307" description="Elbow_extensor: Hill constant B_rel,0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.001" max="100" start="2" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.S_e" valueReference="6308" description="Elbow_extensor: eccentric/concentric slope ratio at v = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="100" start="2" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.F_e" valueReference="6309" description="Elbow_extensor: eccentric force asymptote factor" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1" max="10" start="1.5" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.L_PEE0" valueReference="6310" description="Elbow_extensor: PEE rest length relative to l_CE_opt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="10" start="0.95" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.nu_PEE" valueReference="6311" description="Elbow_extensor: PEE exponent" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="10" start="2.5" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.F_PEE_rel" valueReference="6312" description="Elbow_extensor: PEE force at (1 + delta_W_des) l_CE_opt, relative to F_max" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="100" start="2" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.l_SEE0" valueReference="6313" description="Elbow_extensor: SEE rest length" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="1" start="0.187" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.delta_U_SEE_nll" valueReference="6314" description="Elbow_extensor: relative SEE stretch at the end of the toe region" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0001" max="1" start="0.0425" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.delta_U_SEE_l" valueReference="6315" description="Elbow_extensor: relative SEE stretch of the linear region" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0001" max="1" start="0.017" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.delta_F_SEE0" valueReference="6316" description="Elbow_extensor: SEE force at the end of the toe region" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.01" max="100000" start="620" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.D_SE" valueReference="6317" description="Elbow_extensor: SDE damping scale" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="10" start="0.3" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.R_SE" valueReference="6318" description="Elbow_extensor: SDE offset" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.01" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.hatze_m" valueReference="6350" description="Elbow_extensor: Hatze rate constant m" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.1" max="100" start="11.3" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.hatze_c" valueReference="6351" description="Elbow_extensor: Hatze constant c" causality="parameter" variability="fixed" initial="exact">
      <Real unit="mol/l" min="0.0000001" max="0.01" start="0.000137" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.hatze_eta" valueReference="6352" description="Elbow_extensor: Hatze constant eta" causality="parameter" variability="fixed" initial="exact">
      <Real unit="l/mol" min="100" max="10000000" start="52700" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.hatze_k" valueReference="6353" description="Elbow_extensor: Hatze length constant k" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1" max="10" start="2.9" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.q0" valueReference="6354" description="Elbow_extensor: minimum activity q0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0001" max="0.5" start="0.005" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.hatze_nu" valueReference="6355" description="Elbow_extensor: Hatze exponent nu" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="10" start="3" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.F_max" valueReference="6400" description="biart_flexor: maximum isometric CE force" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="1" max="100000" start="414" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.l_CE_opt" valueReference="6401" description="biart_flexor: optimal CE length" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="1" start="0.151" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.delta_W_des" valueReference="6402" description="biart_flexor: width of the descending force-length limb" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.01" max="10" start="0.45" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.delta_W_asc" valueReference="6403" description="biart_flexor: width of the ascending force-length limb" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.01" max="10" start="0.45" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.nu_CE_des" valueReference="6404" description="biart_flexor: exponent of the descending limb" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="10" start="1.5" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.nu_CE_asc" valueReference="6405" description="biart_flexor: exponent of the ascending limb" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="10" start="3" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.A_rel0" valueReference="6406" description="biart_flexor: Hill constant A_rel,0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.001" max="10" start="0.2" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.B_rel0" valueReference="6407" description="biart_flexor: Hill constant B_rel,0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.001" max="100" start="2" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.S_e" valueReference="6408" description="biart_flexor: eccentric/concentric slope ratio at v = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="100" start="2" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.F_e" valueReference="6409" description="biart_flexor: eccentric force asymptote factor" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1" max="10" start="1.5" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.L_PEE0" valueReference="6410" description="biart_flexor: PEE rest length relative to l_CE_opt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="10" start="0.95" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.nu_PEE" valueReference="6411" description="biart_flexor: PEE exponent" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="10" start="2.5" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.F_PEE_rel" valueReference="6412" description="biart_flexor: PEE force at (1 + delta_W_des) l_CE_opt, relative to F_max" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="100" start="2" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.l_SEE0" valueReference="6413" description="biart_flexor: SEE rest length" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="1" start="0.245" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.delta_U_SEE_nll" valueReference="6414" description="biart_flexor: relative SEE stretch at the end of the toe region" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0001" max="1" start="0.0425" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.delta_U_SEE_l" valueReference="6415" description="biart_flexor: relative SEE stretch of the linear region" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0001" max="1" start="0.017" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.delta_F_SEE0" valueReference="6416" description="biart_flexor: SEE force at the end of the toe region" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.01" max="100000" start="165.60000000000002" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.D_SE" valueReference="6417" description="biart_flexor: SDE damping scale" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="10" start="0.3" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.R_SE" valueReference="6418" description="biart_flexor: SDE offset" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.01" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.hatze_m" valueReference="6450" description="biart_flexor: Hatze rate constant m" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.1" max="100" start="11.3" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.hatze_c" valueReference="6451" description="biart_flexor: Hatze constant c" causality="parameter" variability="fixed" initial="exact">
      <Real unit="mol/l" min="0.0000001" max="0.01" start="0.000137" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.hatze_eta" valueReference="6452" description="biart_flexor: Hatze constant eta" causality="parameter" variability="fixed" initial="exact">
      <Real unit="l/mol" min="100" max="10000000" start="52700" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.hatze_k" valueReference="6453" description="biart_flexor: Hatze length constant k" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1" max="10" start="2.9" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.q0" valueReference="6454" description="biart_flexor: minimum activity q0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0001" max="0.5" start="0.005" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.hatze_nu" valueReference="6455" description="biart_flexor: Hatze exponent nu" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="10" start="3" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.F_max" valueReference="6500" description="biart_extensor: maximum isometric CE force" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="1" max="100000" start="603" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.l_CE_opt" valueReference="6501" description="biart_extensor: optimal CE length" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="1" start="0.152" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.delta_W_des" valueReference="6502" description="biart_extensor: width of the descending force-length limb" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.01" max="10" start="0.45" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.delta_W_asc" valueReference="6503" description="biart_extensor: width of the ascending force-length limb" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.01" max="10" start="0.45" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.nu_CE_des" valueReference="6504" description="biart_extensor: exponent of the descending limb" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="10" start="1.5" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.nu_CE_asc" valueReference="6505" description="biart_extensor: exponent of the ascending limb" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="10" start="3" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.A_rel0" valueReference="6506" description="biart_extensor: Hill constant A_rel,0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.001" max="10" start="0.2" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.B_rel0" valueReference="6507" description="biart_extensor: Hill constant B_rel,0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.001" max="100" start="2" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.S_e" valueReference="6508" description="biart_extensor: eccentric/concentric slope ratio at v = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="100" start="2" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.F_e" valueReference="6509" description="biart_extensor: eccentric force asymptote factor" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1" max="10" start="1.5" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.L_PEE0" valueReference="6510" description="biart_extensor: PEE rest length relative to l_CE_opt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="10" start="0.95" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.nu_PEE" valueReference="6511" description="biart_extensor: PEE exponent" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="10" start="2.5" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.F_PEE_rel" valueReference="6512" description="biart_extensor: PEE force at (1 + delta_W_des) l_CE_opt, relative to F_max" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="100" start="2" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.l_SEE0" valueReference="6513" description="biart_extensor: SEE rest length" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="1" start="0.26" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.delta_U_SEE_nll" valueReference="6514" description="biart_extensor: relative SEE stretch at the end of the toe region" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0001" max="1" start="0.0425" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.delta_U_SEE_l" valueReference="6515" description="biart_extensor: relative SEE stretch of the linear region" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0001" max="1" start="0.017" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.delta_F_SEE0" valueReference="6516" description="biart_extensor: SEE force at the end of the toe region" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.01" max="100000" start="241.20000000000002" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.D_SE" valueReference="6517" description="biart_extensor: SDE damping scale" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="10" start="0.3" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.R_SE" valueReference="6518" description="biart_extensor: SDE offset" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.01" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.hatze_m" valueReference="6550" description="biart_extensor: Hatze rate constant m" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.1" max="100" start="11.3" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.hatze_c" valueReference="6551" description="biart_extensor: Hatze constant c" causality="parameter" variability="fixed" initial="exact">
      <Real unit="mol/l" min="0.0000001" max="0.01" start="0.000137" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.hatze_eta" valueReference="6552" description="biart_extensor: Hatze constant eta" causality="parameter" variability="fixed" initial="exact">
      <Real unit="l/mol" min="100" max="10000000" start="52700" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.hatze_k" valueReference="6553" description="biart_extensor: Hatze length constant k" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1" max="10" start="2.9" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.q0" valueReference="6554" description="biart_extensor: minimum activity q0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0001" max="0.5" start="0.005" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.hatze_nu" valueReference="6555" description="biart_extensor: Hatze exponent nu" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="10" start="3" />
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="13" dependencies="" />
      <Unknown index="14" dependencies="" />
      <Unknown index="15" dependencies="" />
      <Unknown index="16" dependencies="" />
      <Unknown index="17" dependencies="7 8 9 10 11 12" />
      <Unknown index="18" dependencies="7 8 9 10 11 12" />
      <Unknown index="19" dependencies="" />
      <Unknown index="20" dependencies="" />
      <Unknown index="21" dependencies="7 8 9 10 11 12" />
      <Unknown index="22" dependencies="7 8 9 10 11 12" />
      <Unknown index="23" dependencies="7 8 9 10 11 12" />
      <Unknown index="24" dependencies="7 8 9 10 11 12" />
      <Unknown index="25" dependencies="7 8 9 10 11 12" />
      <Unknown index="26" dependencies="7 8 9 10 11 12" />
      <Unknown index="27" dependencies="" />
      <Unknown index="28" dependencies="" />
      <Unknown index="29" dependencies="" />
      <Unknown index="30" dependencies="" />
      <Unknown index="31" dependencies="" />
      <Unknown index="32" dependencies="" />
      <Unknown index="33" dependencies="1" />
      <Unknown index="34" dependencies="" />
      <Unknown index="35" dependencies="" />
      <Unknown index="36" dependencies="" />
      <Unknown index="37" dependencies="" />
      <Unknown index="38" dependencies="" />
      <Unknown index="39" dependencies="" />
      <Unknown index="40" dependencies="" />
      <Unknown index="41" dependencies="" />
      <Unknown index="42" dependencies="" />
      <Unknown index="43" dependencies="" />
      <Unknown index="44" dependencies="" />
      <Unknown index="45" dependencies="" />
      <Unknown index="46" dependencies="" />
      <Unknown index="47" dependencies="" />
      <Unknown index="48" dependencies="" />
      <Unknown index="49" dependencies="" />
      <Unknown index="50" dependencies="" />
      <Unknown index="51" dependencies="" />
      <Unknown index="52" dependencies="" />
      <Unknown index="53" dependencies="" />
      <Unknown index="54" dependencies="" />
      <Unknown index="55" dependencies="" />
      <Unknown index="56" dependencies="" />
      <Unknown index="57" dependencies="" />
      <Unknown index="58" dependencies="" />
      <Unknown index="59" dependencies="" />
      <Unknown index="60" dependencies="" />
      <Unknown index="61" dependencies="" />
      <Unknown index="62" dependencies="2" />
      <Unknown index="63" dependencies="" />
      <Unknown index="64" dependencies="" />
      <Unknown index="65" dependencies="" />
      <Unknown index="66" dependencies="" />
      <Unknown index="67" dependencies="" />
      <Unknown index="68" dependencies="" />
      <Unknown index="69" dependencies="" />
      <Unknown index="70" dependencies="" />
      <Unknown index="71" dependencies="" />
      <Unknown index="72" dependencies="" />
      <Unknown index="73" dependencies="" />
      <Unknown index="74" dependencies="" />
      <Unknown index="75" dependencies="" />
      <Unknown index="76" dependencies="" />
      <Unknown index="77" dependencies="" />
      <Unknown index="78" dependencies="" />
      <Unknown index="79" dependencies="" />
      <Unknown index="80" dependencies="" />
      <Unknown index="81" dependencies="" />
      <Unknown index="82" dependencies="" />
      <Unknown index="83" dependencies="" />
      <Unknown index="84" dependencies="" />
      <Unknown index="85" dependencies="" />
      <Unknown index="86" dependencies="" />
      <Unknown index="87" dependencies="" />
      <Unknown index="88" dependencies="" />
      <Unknown index="89" dependencies="" />
      <Unknown index="90" dependencies="" />
      <Unknown index="91" dependencies="3" />
      <Unknown index="92" dependencies="" />
      <Unknown index="93" dependencies="" />
      <Unknown index="94" dependencies="" />
      <Unknown index="95" dependencies="" />
      <Unknown index="96" dependencies="" />
      <Unknown index="97" dependencies="" />
      <Unknown index="98" dependencies="" />
      <Unknown index="99" dependencies="" />
      <Unknown index="100" dependencies="" />
      <Unknown index="101" dependencies="" />
      <Unknown index="102" dependencies="" />
      <Unknown index="103" dependencies="" />
      <Unknown index="104" dependencies="" />
      <Unknown index="105" dependencies="" />
      <Unknown index="106" dependencies="" />
      <Unknown index="107" dependencies="" />
      <Unknown index="108" dependencies="" />
      <Unknown index="109" dependencies="" />
      <Unknown index="110" dependencies="" />
      <Unknown index="111" dependencies="" />
      <Unknown index="112" dependencies="" />
      <Unknown index="113" dependencies="" />
      <Unknown index="114" dependencies="" />
      <Unknown index="115" dependencies="" />
      <Unknown index="116" dependencies="" />
      <Unknown index="117" dependencies="" />
      <Unknown index="118" dependencies="" />
      <Unknown index="119" dependencies="" />
      <Unknown index="120" dependencies="4" />
      <Unknown index="121" dependencies="" />
      <Unknown index="122" dependencies="" />
      <Unknown index="123" dependencies="" />
      <Unknown index="124" dependencies="" />
      <Unknown index="125" dependencies="" />
      <Unknown index="126" dependencies="" />
      <Unknown index="127" dependencies="" />
      <Unknown index="128" dependencies="" />
      <Unknown index="129" dependencies="" />
      <Unknown index="130" dependencies="" />
      <Unknown index="131" dependencies="" />
      <Unknown index="132" dependencies="" />
      <Unknown index="133" dependencies="" />
      <Unknown index="134" dependencies="" />
      <Unknown index="135" dependencies="" />
      <Unknown index="136" dependencies="" />
      <Unknown index="137" dependencies="" />
      <Unknown index="138" dependencies="" />
      <Unknown index="139" dependencies="" />
      <Unknown index="140" dependencies="" />
      <Unknown index="141" dependencies="" />
      <Unknown index="142" dependencies="" />
      <Unknown index="143" dependencies="" />
      <Unknown index="144" dependencies="" />
      <Unknown index="145" dependencies="" />
      <Unknown index="146" dependencies="" />
      <Unknown index="147" dependencies="" />
      <Unknown index="148" dependencies="" />
      <Unknown index="149" dependencies="5" />
      <Unknown index="150" dependencies="" />
      <Unknown index="151" dependencies="" />
      <Unknown index="152" dependencies="" />
      <Unknown index="153" dependencies="" />
      <Unknown index="154" dependencies="" />
      <Unknown index="155" dependencies="" />
      <Unknown index="156" dependencies="" />
      <Unknown index="157" dependencies="" />
      <Unknown index="158" dependencies="" />
      <Unknown index="159" dependencies="" />
      <Unknown index="160" dependencies="" />
      <Unknown index="161" dependencies="" />
      <Unknown index="162" dependencies="" />
      <Unknown index="163" dependencies="" />
      <Unknown index="164" dependencies="" />
      <Unknown index="165" dependencies="" />
      <Unknown index="166" dependencies="" />
      <Unknown index="167" dependencies="" />
      <Unknown index="168" dependencies="" />
      <Unknown index="169" dependencies="" />
      <Unknown index="170" dependencies="" />
      <Unknown index="171" dependencies="" />
      <Unknown index="172" dependencies="" />
      <Unknown index="173" dependencies="" />
      <Unknown index="174" dependencies="" />
      <Unknown index="175" dependencies="" />
      <Unknown index="176" dependencies="" />
      <Unknown index="177" dependencies="" />
      <Unknown index="178" dependencies="6" />
      <Unknown index="179" dependencies="" />
      <Unknown index="180" dependencies="" />
      <Unknown index="181" dependencies="" />
      <Unknown index="182" dependencies="" />
      <Unknown index="183" dependencies="" />
      <Unknown index="184" dependencies="" />
      <Unknown index="185" dependencies="" />
      <Unknown index="186" dependencies="" />
      <Unknown index="187" dependencies="" />
      <Unknown index="188" dependencies="" />
      <Unknown index="189" dependencies="" />
      <Unknown index="190" dependencies="" />
      <Unknown index="191" dependencies="" />
      <Unknown index="192" dependencies="" />
      <Unknown index="193" dependencies="" />
      <Unknown index="194" dependencies="" />
      <Unknown index="195" dependencies="" />
      <Unknown index="196" dependencies="" />
      <Unknown index="197" dependencies="" />
      <Unknown index="198" dependencies="" />
      <Unknown index="199" dependencies="" />
      <Unknown index="200" dependencies="" />
      <Unknown index="201" dependencies="" />
      <Unknown index="202" dependencies="" />
      <Unknown index="203" dependencies="" />
      <Unknown index="204" dependencies="" />
      <Unknown index="205" dependencies="" />
      <Unknown index="206" dependencies="" />
    </Outputs>
    <InitialUnknowns>
      <Unknown index="13" dependencies="207 210 213" />
      <Unknown index="14" dependencies="214" />
      <Unknown index="15" dependencies="207 215" />
      <Unknown index="16" dependencies="216" />
      <Unknown index="17" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 207 208 209 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 374 375 376 377 378" />
      <Unknown index="18" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 207 208 209 210 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 374 375 376 377 378" />
      <Unknown index="19" dependencies="1 2 5 6 207 209 210 213 214 215 216 222 223 226 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 274 275 276 277 278 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 374 375 376 377 378" />
      <Unknown index="20" dependencies="3 4 5 6 207 209 210 213 214 215 216 222 223 226 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 374 375 376 377 378" />
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 207 208 209 210 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 374 375 376 377 378" />
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 207 208 209 210 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 374 375 376 377 378" />
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 207 208 209 210 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 374 375 376 377 378" />
      <Unknown index="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 207 208 209 210 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 374 375 376 377 378" />
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 207 208 209 210 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 374 375 376 377 378" />
      <Unknown index="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 207 208 209 210 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 374 375 376 377 378" />
      <Unknown index="27" dependencies="" />
      <Unknown index="28" dependencies="207 210 213 223" />
      <Unknown index="29" dependencies="" />
      <Unknown index="30" dependencies="207 210 213 223" />
      <Unknown index="31" dependencies="207 210 213 214 223 227" />
      <Unknown index="32" dependencies="207 210 213 214 223 227" />
      <Unknown index="33" dependencies="1" />
      <Unknown index="34" dependencies="1" />
      <Unknown index="35" dependencies="1 207 210 213 222 229 230 231 232 233 234 239 240 241 242 243 244 245 249 250 251 252 253" />
      <Unknown index="36" dependencies="1 207 210 213 222 229 230 231 232 233 234 239 240 241 242 243 244 245 249 250 251 252 253" />
      <Unknown index="37" dependencies="1 207 209 213 215 222 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 249 250 251 252 253" />
      <Unknown index="38" dependencies="207 210 213 222" />
      <Unknown index="39" dependencies="207 213 215 222" />
      <Unknown index="40" dependencies="1 207 209 210 213 215 222 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 249 250 251 252 253" />
      <Unknown index="41" dependencies="1 207 209 210 213 215 222 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 249 250 251 252 253" />
      <Unknown index="42" dependencies="1 207 209 210 213 222 229 230 231 232 233 234 239 240 241 242 243 244 245 249 250 251 252 253" />
      <Unknown index="43" dependencies="1 207 209 210 213 222 229 230 231 232 233 234 239 240 241 242 243 244 245 249 250 251 252 253" />
      <Unknown index="44" dependencies="1 207 209 213 215 222 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 249 250 251 252 253" />
      <Unknown index="45" dependencies="1 207 210 213 222 229 230 231 232 233 234 239 240 241 242 243 244 245 249 250 251 252 253" />
      <Unknown index="46" dependencies="207 210 213 222" />
      <Unknown index="47" dependencies="" />
      <Unknown index="48" dependencies="" />
      <Unknown index="49" dependencies="" />
      <Unknown index="50" dependencies="207 210 213 222" />
      <Unknown index="51" dependencies="207 210 213 222" />
      <Unknown index="52" dependencies="207 210 213 222" />
      <Unknown index="53" dependencies="207 210 213 222" />
      <Unknown index="54" dependencies="207 210 213 222" />
      <Unknown index="55" dependencies="207 210 213 222" />
      <Unknown index="56" dependencies="1 207 209 210 213 215 222 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 249 250 251 252 253" />
      <Unknown index="57" dependencies="1 207 209 210 213 215 222 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 249 250 251 252 253" />
      <Unknown index="58" dependencies="1 207 209 210 213 215 222 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 249 250 251 252 253" />
      <Unknown index="59" dependencies="1 207 209 210 213 215 222 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 249 250 251 252 253" />
      <Unknown index="60" dependencies="1 207 209 210 213 215 222 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 249 250 251 252 253" />
      <Unknown index="61" dependencies="1 207 209 210 213 215 222 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 249 250 251 252 253" />
      <Unknown index="62" dependencies="2" />
      <Unknown index="63" dependencies="2" />
      <Unknown index="64" dependencies="2 207 210 213 222 254 255 256 257 258 259 264 265 266 267 268 269 270 274 275 276 277 278" />
      <Unknown index="65" dependencies="2 207 210 213 222 254 255 256 257 258 259 264 265 266 267 268 269 270 274 275 276 277 278" />
      <Unknown index="66" dependencies="2 207 209 213 215 222 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 274 275 276 277 278" />
      <Unknown index="67" dependencies="207 210 213 222" />
      <Unknown index="68" dependencies="207 213 215 222" />
      <Unknown index="69" dependencies="2 207 209 210 213 215 222 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 274 275 276 277 278" />
      <Unknown index="70" dependencies="2 207 209 210 213 215 222 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 274 275 276 277 278" />
      <Unknown index="71" dependencies="2 207 209 210 213 222 254 255 256 257 258 259 264 265 266 267 268 269 270 274 275 276 277 278" />
      <Unknown index="72" dependencies="2 207 209 210 213 222 254 255 256 257 258 259 264 265 266 267 268 269 270 274 275 276 277 278" />
      <Unknown index="73" dependencies="2 207 209 213 215 222 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 274 275 276 277 278" />
      <Unknown index="74" dependencies="2 207 210 213 222 254 255 256 257 258 259 264 265 266 267 268 269 270 274 275 276 277 278" />
      <Unknown index="75" dependencies="207 210 213 222" />
      <Unknown index="76" dependencies="" />
      <Unknown index="77" dependencies="" />
      <Unknown index="78" dependencies="" />
      <Unknown index="79" dependencies="207 210 213 222" />
      <Unknown index="80" dependencies="207 210 213 222" />
      <Unknown index="81" dependencies="207 210 213 222" />
      <Unknown index="82" dependencies="207 210 213 222" />
      <Unknown index="83" dependencies="207 210 213 222" />
      <Unknown index="84" dependencies="207 210 213 222" />
      <Unknown index="85" dependencies="2 207 209 210 213 215 222 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 274 275 276 277 278" />
      <Unknown index="86" dependencies="2 207 209 210 213 215 222 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 274 275 276 277 278" />
      <Unknown index="87" dependencies="2 207 209 210 213 215 222 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 274 275 276 277 278" />
      <Unknown index="88" dependencies="2 207 209 210 213 215 222 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 274 275 276 277 278" />
      <Unknown index="89" dependencies="2 207 209 210 213 215 222 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 274 275 276 277 278" />
      <Unknown index="90" dependencies="2 207 209 210 213 215 222 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 274 275 276 277 278" />
      <Unknown index="91" dependencies="3" />
      <Unknown index="92" dependencies="3" />
      <Unknown index="93" dependencies="3 214 222 223 226 279 280 281 282 283 284 289 290 291 292 293 294 295 299 300 301 302 303" />
      <Unknown index="94" dependencies="3 214 222 223 226 279 280 281 282 283 284 289 290 291 292 293 294 295 299 300 301 302 303" />
      <Unknown index="95" dependencies="3 209 214 216 222 223 226 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 299 300 301 302 303" />
      <Unknown index="96" dependencies="214 222 223 226" />
      <Unknown index="97" dependencies="214 216 222 223 226" />
      <Unknown index="98" dependencies="3 209 214 216 222 223 226 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 299 300 301 302 303" />
      <Unknown index="99" dependencies="3 209 214 216 222 223 226 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 299 300 301 302 303" />
      <Unknown index="100" dependencies="3 209 214 222 223 226 279 280 281 282 283 284 289 290 291 292 293 294 295 299 300 301 302 303" />
      <Unknown index="101" dependencies="3 209 214 222 223 226 279 280 281 282 283 284 289 290 291 292 293 294 295 299 300 301 302 303" />
      <Unknown index="102" dependencies="3 209 214 216 222 223 226 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 299 300 301 302 303" />
      <Unknown index="103" dependencies="3 214 222 223 226 279 280 281 282 283 284 289 290 291 292 293 294 295 299 300 301 302 303" />
      <Unknown index="104" dependencies="" />
      <Unknown index="105" dependencies="214 222 223 226" />
      <Unknown index="106" dependencies="207 210 213 222" />
      <Unknown index="107" dependencies="207 210 213 222" />
      <Unknown index="108" dependencies="207 210 213 214 222 223 226" />
      <Unknown index="109" dependencies="207 210 213 214 222 223 226" />
      <Unknown index="110" dependencies="207 210 213 214 222 223 226" />
      <Unknown index="111" dependencies="207 210 213 214 222 223 226" />
      <Unknown index="112" dependencies="207 210 213 214 223 226" />
      <Unknown index="113" dependencies="207 210 213 214 223 226" />
      <Unknown index="114" dependencies="3 207 209 210 213 214 216 222 223 226 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 299 300 301 302 303" />
      <Unknown index="115" dependencies="3 207 209 210 213 214 216 222 223 226 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 299 300 301 302 303" />
      <Unknown index="116" dependencies="3 209 214 216 222 223 226 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 299 300 301 302 303" />
      <Unknown index="117" dependencies="3 207 209 210 213 214 216 222 223 226 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 299 300 301 302 303" />
      <Unknown index="118" dependencies="3 207 209 210 213 214 216 222 223 226 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 299 300 301 302 303" />
      <Unknown index="119" dependencies="3 209 214 216 222 223 226 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 299 300 301 302 303" />
      <Unknown index="120" dependencies="4" />
      <Unknown index="121" dependencies="4" />
      <Unknown index="122" dependencies="4 214 222 223 226 304 305 306 307 308 309 314 315 316 317 318 319 320 324 325 326 327 328" />
      <Unknown index="123" dependencies="4 214 222 223 226 304 305 306 307 308 309 314 315 316 317 318 319 320 324 325 326 327 328" />
      <Unknown index="124" dependencies="4 209 214 216 222 223 226 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 324 325 326 327 328" />
      <Unknown index="125" dependencies="214 222 223 226" />
      <Unknown index="126" dependencies="214 216 222 223 226" />
      <Unknown index="127" dependencies="4 209 214 216 222 223 226 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 324 325 326 327 328" />
      <Unknown index="128" dependencies="4 209 214 216 222 223 226 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 324 325 326 327 328" />
      <Unknown index="129" dependencies="4 209 214 222 223 226 304 305 306 307 308 309 314 315 316 317 318 319 320 324 325 326 327 328" />
      <Unknown index="130" dependencies="4 209 214 222 223 226 304 305 306 307 308 309 314 315 316 317 318 319 320 324 325 326 327 328" />
      <Unknown index="131" dependencies="4 209 214 216 222 223 226 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 324 325 326 327 328" />
      <Unknown index="132" dependencies="4 214 222 223 226 304 305 306 307 308 309 314 315 316 317 318 319 320 324 325 326 327 328" />
      <Unknown index="133" dependencies="" />
      <Unknown index="134" dependencies="214 222 223 226" />
      <Unknown index="135" dependencies="207 210 213 222" />
      <Unknown index="136" dependencies="207 210 213 222" />
      <Unknown index="137" dependencies="207 210 213 214 222 223 226" />
      <Unknown index="138" dependencies="207 210 213 214 222 223 226" />
      <Unknown index="139" dependencies="207 210 213 214 222 223 226" />
      <Unknown index="140" dependencies="207 210 213 214 222 223 226" />
      <Unknown index="141" dependencies="207 210 213 214 223 226" />
      <Unknown index="142" dependencies="207 210 213 214 223 226" />
      <Unknown index="143" dependencies="4 207 209 210 213 214 216 222 223 226 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 324 325 326 327 328" />
      <Unknown index="144" dependencies="4 207 209 210 213 214 216 222 223 226 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 324 325 326 327 328" />
      <Unknown index="145" dependencies="4 209 214 216 222 223 226 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 324 325 326 327 328" />
      <Unknown index="146" dependencies="4 207 209 210 213 214 216 222 223 226 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 324 325 326 327 328" />
      <Unknown index="147" dependencies="4 207 209 210 213 214 216 222 223 226 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 324 325 326 327 328" />
      <Unknown index="148" dependencies="4 209 214 216 222 223 226 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 324 325 326 327 328" />
      <Unknown index="149" dependencies="5" />
      <Unknown index="150" dependencies="5" />
      <Unknown index="151" dependencies="5 207 210 213 214 222 223 226 329 330 331 332 333 334 339 340 341 342 343 344 345 349 350 351 352 353" />
      <Unknown index="152" dependencies="5 207 210 213 214 222 223 226 329 330 331 332 333 334 339 340 341 342 343 344 345 349 350 351 352 353" />
      <Unknown index="153" dependencies="5 207 209 210 213 214 215 216 222 223 226 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 349 350 351 352 353" />
      <Unknown index="154" dependencies="207 210 213 214 222 223 226" />
      <Unknown index="155" dependencies="207 210 213 214 215 216 222 223 226" />
      <Unknown index="156" dependencies="5 207 209 210 213 214 215 216 222 223 226 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 349 350 351 352 353" />
      <Unknown index="157" dependencies="5 207 209 210 213 214 215 216 222 223 226 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 349 350 351 352 353" />
      <Unknown index="158" dependencies="5 207 209 210 213 214 222 223 226 329 330 331 332 333 334 339 340 341 342 343 344 345 349 350 351 352 353" />
      <Unknown index="159" dependencies="5 207 209 210 213 214 222 223 226 329 330 331 332 333 334 339 340 341 342 343 344 345 349 350 351 352 353" />
      <Unknown index="160" dependencies="5 207 209 210 213 214 215 216 222 223 226 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 349 350 351 352 353" />
      <Unknown index="161" dependencies="5 207 210 213 214 222 223 226 329 330 331 332 333 334 339 340 341 342 343 344 345 349 350 351 352 353" />
      <Unknown index="162" dependencies="207 210 213 214 222 223 226" />
      <Unknown index="163" dependencies="207 210 213 214 222 223 226" />
      <Unknown index="164" dependencies="" />
      <Unknown index="165" dependencies="" />
      <Unknown index="166" dependencies="207 210 213 214 222 223 226" />
      <Unknown index="167" dependencies="207 210 213 214 222 223 226" />
      <Unknown index="168" dependencies="207 210 213 214 222 223 226" />
      <Unknown index="169" dependencies="207 210 213 214 222 223 226" />
      <Unknown index="170" dependencies="207 210 213 214 223 226" />
      <Unknown index="171" dependencies="207 210 213 214 223 226" />
      <Unknown index="172" dependencies="5 207 209 210 213 214 215 216 222 223 226 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 349 350 351 352 353" />
      <Unknown index="173" dependencies="5 207 209 210 213 214 215 216 222 223 226 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 349 350 351 352 353" />
      <Unknown index="174" dependencies="5 207 209 210 213 214 215 216 222 223 226 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 349 350 351 352 353" />
      <Unknown index="175" dependencies="5 207 209 210 213 214 215 216 222 223 226 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 349 350 351 352 353" />
      <Unknown index="176" dependencies="5 207 209 210 213 214 215 216 222 223 226 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 349 350 351 352 353" />
      <Unknown index="177" dependencies="5 207 209 210 213 214 215 216 222 223 226 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 349 350 351 352 353" />
      <Unknown index="178" dependencies="6" />
      <Unknown index="179" dependencies="6" />
      <Unknown index="180" dependencies="6 207 210 213 214 222 223 226 354 355 356 357 358 359 364 365 366 367 368 369 370 374 375 376 377 378" />
      <Unknown index="181" dependencies="6 207 210 213 214 222 223 226 354 355 356 357 358 359 364 365 366 367 368 369 370 374 375 376 377 378" />
      <Unknown index="182" dependencies="6 207 209 210 213 214 215 216 222 223 226 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 374 375 376 377 378" />
      <Unknown index="183" dependencies="207 210 213 214 222 223 226" />
      <Unknown index="184" dependencies="207 210 213 214 215 216 222 223 226" />
      <Unknown index="185" dependencies="6 207 209 210 213 214 215 216 222 223 226 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 374 375 376 377 378" />
      <Unknown index="186" dependencies="6 207 209 210 213 214 215 216 222 223 226 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 374 375 376 377 378" />
      <Unknown index="187" dependencies="6 207 209 210 213 214 222 223 226 354 355 356 357 358 359 364 365 366 367 368 369 370 374 375 376 377 378" />
      <Unknown index="188" dependencies="6 207 209 210 213 214 222 223 226 354 355 356 357 358 359 364 365 366 367 368 369 370 374 375 376 377 378" />
      <Unknown index="189" dependencies="6 207 209 210 213 214 215 216 222 223 226 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 374 375 376 377 378" />
      <Unknown index="190" dependencies="6 207 210 213 214 222 223 226 354 355 356 357 358 359 364 365 366 367 368 369 370 374 375 376 377 378" />
      <Unknown index="191" dependencies="207 210 213 214 222 223 226" />
      <Unknown index="192" dependencies="207 210 213 214 222 223 226" />
      <Unknown index="193" dependencies="" />
      <Unknown index="194" dependencies="" />
      <Unknown index="195" dependencies="207 210 213 214 222 223 226" />
      <Unknown index="196" dependencies="207 210 213 214 222 223 226" />
      <Unknown index="197" dependencies="207 210 213 214 222 223 226" />
      <Unknown index="198" dependencies="207 210 213 214 222 223 226" />
      <Unknown index="199" dependencies="207 210 213 214 223 226" />
      <Unknown index="200" dependencies="207 210 213 214 223 226" />
      <Unknown index="201" dependencies="6 207 209 210 213 214 215 216 222 223 226 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 374 375 376 377 378" />
      <Unknown index="202" dependencies="6 207 209 210 213 214 215 216 222 223 226 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 374 375 376 377 378" />
      <Unknown index="203" dependencies="6 207 209 210 213 214 215 216 222 223 226 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 374 375 376 377 378" />
      <Unknown index="204" dependencies="6 207 209 210 213 214 215 216 222 223 226 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 374 375 376 377 378" />
      <Unknown index="205" dependencies="6 207 209 210 213 214 215 216 222 223 226 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 374 375 376 377 378" />
      <Unknown index="206" dependencies="6 207 209 210 213 214 215 216 222 223 226 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 374 375 376 377 378" />
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
