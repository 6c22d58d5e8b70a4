<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Controller" guid="{19c5a28d-65a1-4b3f-10bd-90a45965efc8}" description="Neural controller of Stollenmaier, Ilg &amp; Haeufle (2020) for the 6 muscles of Arm26: triphasic open loop (eq. 2, onset 0.1 s) plus delayed muscle-spindle reflex (eq. 4) against a reference lambda(t), u = clip(u_open + u_closed, 0, 1) (eq. 1); fixed communication step, delay a whole number of steps, no direct feedthrough" generationTool="arm26 controller-fmu 0.1.0" generationDateAndTime="2026-12-22T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Controller" canHandleVariableCommunicationStepSize="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true" canBeInstantiatedOnlyOncePerProcess="false" providesDirectionalDerivative="false" />
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit />
    </Unit>
    <Unit name="s">
      <BaseUnit s="1" />
    </Unit>
    <Unit name="m">
      <BaseUnit m="1" />
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1" />
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="warnings: the run went past the reference&apos;s last row" />
    <Category name="logStatusError" description="errors: refused values, steps off the grid, a missing or malformed reference file, calls in the wrong state" />
    <Category name="logStatusFatal" description="fatal: a caught panic; the instance is unusable" />
    <Category name="logCalls" description="debug: instantiation" />
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" tolerance="0.000001" stepSize="0.001" />
  <ModelVariables>
    <ScalarVariable name="Shoulder_Anteversion.l_CE" valueReference="100" description="measured contractile element length (connect Arm26&apos;s output of the same name); the value set at communication point k enters the spindle error l_CE - lambda_k of point k in the fmi2DoStep that starts there and reaches the outputs one delay later: no direct feedthrough" causality="input" variability="continuous">
      <Real unit="m" start="0.134" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.l_CE" valueReference="101" description="measured contractile element length (connect Arm26&apos;s output of the same name); the value set at communication point k enters the spindle error l_CE - lambda_k of point k in the fmi2DoStep that starts there and reaches the outputs one delay later: no direct feedthrough" causality="input" variability="continuous">
      <Real unit="m" start="0.14" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.l_CE" valueReference="102" description="measured contractile element length (connect Arm26&apos;s output of the same name); the value set at communication point k enters the spindle error l_CE - lambda_k of point k in the fmi2DoStep that starts there and reaches the outputs one delay later: no direct feedthrough" causality="input" variability="continuous">
      <Real unit="m" start="0.092" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.l_CE" valueReference="103" description="measured contractile element length (connect Arm26&apos;s output of the same name); the value set at communication point k enters the spindle error l_CE - lambda_k of point k in the fmi2DoStep that starts there and reaches the outputs one delay later: no direct feedthrough" causality="input" variability="continuous">
      <Real unit="m" start="0.093" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.l_CE" valueReference="104" description="measured contractile element length (connect Arm26&apos;s output of the same name); the value set at communication point k enters the spindle error l_CE - lambda_k of point k in the fmi2DoStep that starts there and reaches the outputs one delay later: no direct feedthrough" causality="input" variability="continuous">
      <Real unit="m" start="0.151" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.l_CE" valueReference="105" description="measured contractile element length (connect Arm26&apos;s output of the same name); the value set at communication point k enters the spindle error l_CE - lambda_k of point k in the fmi2DoStep that starts there and reaches the outputs one delay later: no direct feedthrough" causality="input" variability="continuous">
      <Real unit="m" start="0.152" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.v_CE" valueReference="110" description="measured contractile element velocity (connect Arm26&apos;s output of the same name); the value set at communication point k enters the spindle error v_CE - dlambda_k of point k in the fmi2DoStep that starts there and reaches the outputs one delay later: no direct feedthrough" causality="input" variability="continuous">
      <Real unit="m/s" start="0" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.v_CE" valueReference="111" description="measured contractile element velocity (connect Arm26&apos;s output of the same name); the value set at communication point k enters the spindle error v_CE - dlambda_k of point k in the fmi2DoStep that starts there and reaches the outputs one delay later: no direct feedthrough" causality="input" variability="continuous">
      <Real unit="m/s" start="0" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.v_CE" valueReference="112" description="measured contractile element velocity (connect Arm26&apos;s output of the same name); the value set at communication point k enters the spindle error v_CE - dlambda_k of point k in the fmi2DoStep that starts there and reaches the outputs one delay later: no direct feedthrough" causality="input" variability="continuous">
      <Real unit="m/s" start="0" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.v_CE" valueReference="113" description="measured contractile element velocity (connect Arm26&apos;s output of the same name); the value set at communication point k enters the spindle error v_CE - dlambda_k of point k in the fmi2DoStep that starts there and reaches the outputs one delay later: no direct feedthrough" causality="input" variability="continuous">
      <Real unit="m/s" start="0" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.v_CE" valueReference="114" description="measured contractile element velocity (connect Arm26&apos;s output of the same name); the value set at communication point k enters the spindle error v_CE - dlambda_k of point k in the fmi2DoStep that starts there and reaches the outputs one delay later: no direct feedthrough" causality="input" variability="continuous">
      <Real unit="m/s" start="0" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.v_CE" valueReference="115" description="measured contractile element velocity (connect Arm26&apos;s output of the same name); the value set at communication point k enters the spindle error v_CE - dlambda_k of point k in the fmi2DoStep that starts there and reaches the outputs one delay later: no direct feedthrough" causality="input" variability="continuous">
      <Real unit="m/s" start="0" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.u" valueReference="200" description="neural stimulation u = clip(u_open + u_closed, 0, 1) (paper eq. 1; connect to Arm26&apos;s input of the same name); no direct feedthrough: at point k it depends on the inputs of point k - delay/h only; in initialization mode and at t = 0 it is u0" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0" max="1" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.u" valueReference="201" description="neural stimulation u = clip(u_open + u_closed, 0, 1) (paper eq. 1; connect to Arm26&apos;s input of the same name); no direct feedthrough: at point k it depends on the inputs of point k - delay/h only; in initialization mode and at t = 0 it is u0" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0" max="1" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.u" valueReference="202" description="neural stimulation u = clip(u_open + u_closed, 0, 1) (paper eq. 1; connect to Arm26&apos;s input of the same name); no direct feedthrough: at point k it depends on the inputs of point k - delay/h only; in initialization mode and at t = 0 it is u0" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0" max="1" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.u" valueReference="203" description="neural stimulation u = clip(u_open + u_closed, 0, 1) (paper eq. 1; connect to Arm26&apos;s input of the same name); no direct feedthrough: at point k it depends on the inputs of point k - delay/h only; in initialization mode and at t = 0 it is u0" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0" max="1" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.u" valueReference="204" description="neural stimulation u = clip(u_open + u_closed, 0, 1) (paper eq. 1; connect to Arm26&apos;s input of the same name); no direct feedthrough: at point k it depends on the inputs of point k - delay/h only; in initialization mode and at t = 0 it is u0" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0" max="1" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.u" valueReference="205" description="neural stimulation u = clip(u_open + u_closed, 0, 1) (paper eq. 1; connect to Arm26&apos;s input of the same name); no direct feedthrough: at point k it depends on the inputs of point k - delay/h only; in initialization mode and at t = 0 it is u0" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0" max="1" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.u_open" valueReference="210" description="triphasic open-loop stimulation at t_k = k h (paper eq. 2): u0 before the onset 0.1 s, then u_acc (agonists) or u_min (antagonists) until t1, u_dec until t2, u_final after; muscles not involved keep u0; depends on no input" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0" max="1" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.u_open" valueReference="211" description="triphasic open-loop stimulation at t_k = k h (paper eq. 2): u0 before the onset 0.1 s, then u_acc (agonists) or u_min (antagonists) until t1, u_dec until t2, u_final after; muscles not involved keep u0; depends on no input" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0" max="1" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.u_open" valueReference="212" description="triphasic open-loop stimulation at t_k = k h (paper eq. 2): u0 before the onset 0.1 s, then u_acc (agonists) or u_min (antagonists) until t1, u_dec until t2, u_final after; muscles not involved keep u0; depends on no input" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0" max="1" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.u_open" valueReference="213" description="triphasic open-loop stimulation at t_k = k h (paper eq. 2): u0 before the onset 0.1 s, then u_acc (agonists) or u_min (antagonists) until t1, u_dec until t2, u_final after; muscles not involved keep u0; depends on no input" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0" max="1" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.u_open" valueReference="214" description="triphasic open-loop stimulation at t_k = k h (paper eq. 2): u0 before the onset 0.1 s, then u_acc (agonists) or u_min (antagonists) until t1, u_dec until t2, u_final after; muscles not involved keep u0; depends on no input" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0" max="1" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.u_open" valueReference="215" description="triphasic open-loop stimulation at t_k = k h (paper eq. 2): u0 before the onset 0.1 s, then u_acc (agonists) or u_min (antagonists) until t1, u_dec until t2, u_final after; muscles not involved keep u0; depends on no input" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0" max="1" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.u_closed" valueReference="220" description="delayed spindle reflex (paper eq. 4): (kp (l_CE - lambda) + kd (v_CE - dlambda)) / l_CE_opt of the inputs and reference of grid point k - delay/h, 0 while k &lt; delay/h and when kp = kd = 0; no direct feedthrough" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.u_closed" valueReference="221" description="delayed spindle reflex (paper eq. 4): (kp (l_CE - lambda) + kd (v_CE - dlambda)) / l_CE_opt of the inputs and reference of grid point k - delay/h, 0 while k &lt; delay/h and when kp = kd = 0; no direct feedthrough" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.u_closed" valueReference="222" description="delayed spindle reflex (paper eq. 4): (kp (l_CE - lambda) + kd (v_CE - dlambda)) / l_CE_opt of the inputs and reference of grid point k - delay/h, 0 while k &lt; delay/h and when kp = kd = 0; no direct feedthrough" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.u_closed" valueReference="223" description="delayed spindle reflex (paper eq. 4): (kp (l_CE - lambda) + kd (v_CE - dlambda)) / l_CE_opt of the inputs and reference of grid point k - delay/h, 0 while k &lt; delay/h and when kp = kd = 0; no direct feedthrough" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.u_closed" valueReference="224" description="delayed spindle reflex (paper eq. 4): (kp (l_CE - lambda) + kd (v_CE - dlambda)) / l_CE_opt of the inputs and reference of grid point k - delay/h, 0 while k &lt; delay/h and when kp = kd = 0; no direct feedthrough" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.u_closed" valueReference="225" description="delayed spindle reflex (paper eq. 4): (kp (l_CE - lambda) + kd (v_CE - dlambda)) / l_CE_opt of the inputs and reference of grid point k - delay/h, 0 while k &lt; delay/h and when kp = kd = 0; no direct feedthrough" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.u0" valueReference="300" description="open loop: stimulation holding the start posture, before the onset 0.1 s (and of muscles not involved, throughout)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.05" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.u0" valueReference="301" description="open loop: stimulation holding the start posture, before the onset 0.1 s (and of muscles not involved, throughout)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.05" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.u0" valueReference="302" description="open loop: stimulation holding the start posture, before the onset 0.1 s (and of muscles not involved, throughout)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.0581938922" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.u0" valueReference="303" description="open loop: stimulation holding the start posture, before the onset 0.1 s (and of muscles not involved, throughout)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.1" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.u0" valueReference="304" description="open loop: stimulation holding the start posture, before the onset 0.1 s (and of muscles not involved, throughout)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.1" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.u0" valueReference="305" description="open loop: stimulation holding the start posture, before the onset 0.1 s (and of muscles not involved, throughout)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.1" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.u_dec" valueReference="310" description="open loop: stimulation of the braking phase [t1, t2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.05" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.u_dec" valueReference="311" description="open loop: stimulation of the braking phase [t1, t2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.05" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.u_dec" valueReference="312" description="open loop: stimulation of the braking phase [t1, t2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.0756026199" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.u_dec" valueReference="313" description="open loop: stimulation of the braking phase [t1, t2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.05" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.u_dec" valueReference="314" description="open loop: stimulation of the braking phase [t1, t2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.05" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.u_dec" valueReference="315" description="open loop: stimulation of the braking phase [t1, t2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.05" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.u_final" valueReference="320" description="open loop: stimulation holding the final posture, from t2 on" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.05" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.u_final" valueReference="321" description="open loop: stimulation holding the final posture, from t2 on" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.05" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.u_final" valueReference="322" description="open loop: stimulation holding the final posture, from t2 on" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.1573068077" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.u_final" valueReference="323" description="open loop: stimulation holding the final posture, from t2 on" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.1" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.u_final" valueReference="324" description="open loop: stimulation holding the final posture, from t2 on" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.1" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.u_final" valueReference="325" description="open loop: stimulation holding the final posture, from t2 on" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.1" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.agonist" valueReference="340" description="open loop: an agonist of the movement gets u_acc in the acceleration phase [0.1 s, t1), an antagonist u_min (if involved)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.agonist" valueReference="341" description="open loop: an agonist of the movement gets u_acc in the acceleration phase [0.1 s, t1), an antagonist u_min (if involved)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.agonist" valueReference="342" description="open loop: an agonist of the movement gets u_acc in the acceleration phase [0.1 s, t1), an antagonist u_min (if involved)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.agonist" valueReference="343" description="open loop: an agonist of the movement gets u_acc in the acceleration phase [0.1 s, t1), an antagonist u_min (if involved)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.agonist" valueReference="344" description="open loop: an agonist of the movement gets u_acc in the acceleration phase [0.1 s, t1), an antagonist u_min (if involved)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.agonist" valueReference="345" description="open loop: an agonist of the movement gets u_acc in the acceleration phase [0.1 s, t1), an antagonist u_min (if involved)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.involved" valueReference="350" description="open loop: false keeps u0 in the acceleration phase (the shoulder&apos;s muscles, shoulder locked)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.involved" valueReference="351" description="open loop: false keeps u0 in the acceleration phase (the shoulder&apos;s muscles, shoulder locked)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.involved" valueReference="352" description="open loop: false keeps u0 in the acceleration phase (the shoulder&apos;s muscles, shoulder locked)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.involved" valueReference="353" description="open loop: false keeps u0 in the acceleration phase (the shoulder&apos;s muscles, shoulder locked)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.involved" valueReference="354" description="open loop: false keeps u0 in the acceleration phase (the shoulder&apos;s muscles, shoulder locked)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.involved" valueReference="355" description="open loop: false keeps u0 in the acceleration phase (the shoulder&apos;s muscles, shoulder locked)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true" />
    </ScalarVariable>
    <ScalarVariable name="u_acc" valueReference="400" description="open loop: agonist stimulation of the acceleration phase [0.1 s, t1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.12" />
    </ScalarVariable>
    <ScalarVariable name="u_min" valueReference="401" description="open loop: antagonist stimulation of the acceleration phase [0.1 s, t1) (paper: 0.005)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.005" />
    </ScalarVariable>
    <ScalarVariable name="t1" valueReference="402" description="open loop: end of the acceleration phase, which starts at the fixed onset 0.1 s; put it on the communication grid" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0.2" />
    </ScalarVariable>
    <ScalarVariable name="t2" valueReference="403" description="open loop: start of the final phase (paper: 0.7 s); put it on the communication grid" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0.7" />
    </ScalarVariable>
    <ScalarVariable name="kp" valueReference="410" description="reflex: length gain k_p per l_CE_opt of stretch (kp = kd = 0: pure open loop, no reference file needed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0" />
    </ScalarVariable>
    <ScalarVariable name="kd" valueReference="411" description="reflex: velocity gain k_d per l_CE_opt of stretch velocity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0" />
    </ScalarVariable>
    <ScalarVariable name="delay" valueReference="412" description="reflex: neural delay, a whole number (at least 1) of communication steps when kp or kd is not 0 (checked at the first fmi2DoStep)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="1" start="0.05" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Anteversion.l_CE_opt" valueReference="330" description="reflex: optimal contractile element length that normalises the spindle error (default: the model&apos;s, as Arm26&apos;s parameter of the same name)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="1" start="0.134" />
    </ScalarVariable>
    <ScalarVariable name="Shoulder_Retroversion.l_CE_opt" valueReference="331" description="reflex: optimal contractile element length that normalises the spindle error (default: the model&apos;s, as Arm26&apos;s parameter of the same name)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="1" start="0.14" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_flexor.l_CE_opt" valueReference="332" description="reflex: optimal contractile element length that normalises the spindle error (default: the model&apos;s, as Arm26&apos;s parameter of the same name)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="1" start="0.092" />
    </ScalarVariable>
    <ScalarVariable name="Elbow_extensor.l_CE_opt" valueReference="333" description="reflex: optimal contractile element length that normalises the spindle error (default: the model&apos;s, as Arm26&apos;s parameter of the same name)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="1" start="0.093" />
    </ScalarVariable>
    <ScalarVariable name="biart_flexor.l_CE_opt" valueReference="334" description="reflex: optimal contractile element length that normalises the spindle error (default: the model&apos;s, as Arm26&apos;s parameter of the same name)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="1" start="0.151" />
    </ScalarVariable>
    <ScalarVariable name="biart_extensor.l_CE_opt" valueReference="335" description="reflex: optimal contractile element length that normalises the spindle error (default: the model&apos;s, as Arm26&apos;s parameter of the same name)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="1" start="0.152" />
    </ScalarVariable>
    <ScalarVariable name="reference" valueReference="500" description="reflex: CSV file inside the FMU&apos;s resources folder with lambda, dlambda on the communication grid: header time,&lt;m&gt;.l_CE x 6,&lt;m&gt;.v_CE x 6 (muscles in Arm26&apos;s order), one row per grid point from t = 0, SI units; read in fmi2ExitInitializationMode when kp or kd is not 0" causality="parameter" variability="fixed" initial="exact">
      <String start="reference.csv" />
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="13" dependencies="" />
      <Unknown index="14" dependencies="" />
      <Unknown index="15" dependencies="" />
      <Unknown index="16" dependencies="" />
      <Unknown index="17" dependencies="" />
      <Unknown index="18" dependencies="" />
      <Unknown index="19" dependencies="" />
      <Unknown index="20" dependencies="" />
      <Unknown index="21" dependencies="" />
      <Unknown index="22" dependencies="" />
      <Unknown index="23" dependencies="" />
      <Unknown index="24" dependencies="" />
      <Unknown index="25" dependencies="" />
      <Unknown index="26" dependencies="" />
      <Unknown index="27" dependencies="" />
      <Unknown index="28" dependencies="" />
      <Unknown index="29" dependencies="" />
      <Unknown index="30" dependencies="" />
    </Outputs>
    <InitialUnknowns>
      <Unknown index="13" dependencies="31" />
      <Unknown index="14" dependencies="32" />
      <Unknown index="15" dependencies="33" />
      <Unknown index="16" dependencies="34" />
      <Unknown index="17" dependencies="35" />
      <Unknown index="18" dependencies="36" />
      <Unknown index="19" dependencies="31" />
      <Unknown index="20" dependencies="32" />
      <Unknown index="21" dependencies="33" />
      <Unknown index="22" dependencies="34" />
      <Unknown index="23" dependencies="35" />
      <Unknown index="24" dependencies="36" />
      <Unknown index="25" dependencies="" />
      <Unknown index="26" dependencies="" />
      <Unknown index="27" dependencies="" />
      <Unknown index="28" dependencies="" />
      <Unknown index="29" dependencies="" />
      <Unknown index="30" dependencies="" />
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
