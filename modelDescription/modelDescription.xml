<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="flexblade" guid="{1fa7d852-f814-84e6-3554-9a9fe45f6dae}" description="Flexible wind-turbine blade (Holm-Jorgensen &amp; Nielsen CMS multibody method), nonlinear Newmark integration with moving frames; the Section 5 scene is the default" version="0.2.0" generationTool="flexblade fmu-build" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="flexblade" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m.s">
      <BaseUnit kg="1" m="2" s="-1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logCalls" description="Every FMI function call with its arguments (debug logging only)"/>
    <Category name="logSolver" description="Informational messages of the solver: substep retries, frame updates, setup (debug logging only)"/>
    <Category name="logStatusWarning" description="Warnings (always on unless switched off with fmi2SetDebugLogging)"/>
    <Category name="logStatusError" description="The reason of every call that returns fmi2Error (always on unless switched off with fmi2SetDebugLogging)"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="30.0" stepSize="0.02"/>
  <ModelVariables>
    <ScalarVariable name="blade_file" valueReference="0" description="Blade file(s). Empty: the built-in paper blade of Section 5. &apos;nrel5mw&apos;: the NREL 5-MW blade as BeamDyn describes it (shipped in resources/nrel5mw). Otherwise a path, or several joined by &apos;;&apos; (OpenFAST files of one blade), each absolute or relative to the FMU&apos;s resources directory, then to the current directory. Formats, detected by content: the flexblade CSV, an ElastoDyn blade file, a BeamDyn blade or primary file" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="root_joint" valueReference="1" description="Root joint: 1 hinge about the fixed x1 axis (Section 5), 2 clamped, 3 hinge with prescribed rotor speed (input rotor_speed_in)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="1" max="3"/>
    </ScalarVariable>
    <ScalarVariable name="substructures" valueReference="2" description="Number of substructures along the blade, each with its own moving frame" causality="parameter" variability="fixed" initial="exact">
      <Integer start="2" min="1"/>
    </ScalarVariable>
    <ScalarVariable name="elements" valueReference="3" description="Beam elements per substructure" causality="parameter" variability="fixed" initial="exact">
      <Integer start="10" min="1"/>
    </ScalarVariable>
    <ScalarVariable name="reduction" valueReference="4" description="Model of the substructures (Section 3): 0 full FE model, 1 Craig-Bampton (constraint modes + fixed-fixed interface modes; the outermost substructure, with a free end, has only its inboard boundary), 2 constraint modes + fixed-free interface modes" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="0" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="modes" valueReference="5" description="Fixed-interface normal modes kept per reduced substructure, inner to outer: N integers, one integer for all, or &apos;all&apos;. Empty: the paper&apos;s choice (&apos;3,12&apos; for reduction 1, &apos;9,12&apos; for reduction 2 with 2 substructures, otherwise 12 each). Unused with reduction 0" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="alpha" valueReference="6" description="Newmark numerical damping alpha (Eq. 39)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.08" min="0.0" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="dt" valueReference="7" description="Largest internal time step; a communication step h is split into ceil(h/dt - 1e-9) equal substeps" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.02" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="newton_tol" valueReference="8" description="Relative Newton tolerance: on the error left after an increment (estimated from the contraction) and on the constraint residual, times the blade length" causality="parameter" variability="fixed" initial="exact">
      <Real start="1e-8" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_iterations" valueReference="9" description="Newton iteration cap per step (frame updates included)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="30" min="1"/>
    </ScalarVariable>
    <ScalarVariable name="damping_ratio" valueReference="10" description="Stiffness-proportional structural damping ratio at damping_omega" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="damping_omega" valueReference="11" description="Reference circular frequency of damping_ratio" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="5.15" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity.x1" valueReference="12" description="Gravity, fixed-frame x1 component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity.x2" valueReference="13" description="Gravity, fixed-frame x2 component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity.x3" valueReference="14" description="Gravity, fixed-frame x3 component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="scene_load" valueReference="15" description="Apply the Section 5 load of Eq. 55 at load_radius" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="P0" valueReference="16" description="Eq. 55: edgewise speed-up force amplitude (negative, so that the rotor speeds up in +x1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="-35000.0"/>
    </ScalarVariable>
    <ScalarVariable name="P1" valueReference="17" description="Eq. 55: flapwise force along x1 after the ramp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="150000.0"/>
    </ScalarVariable>
    <ScalarVariable name="p" valueReference="18" description="Eq. 55: relative amplitude of the harmonic part of the flapwise force" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="t1" valueReference="19" description="Eq. 55: end of the edgewise speed-up" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="10.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="t2" valueReference="20" description="Eq. 55: end of the flapwise ramp; must be &gt; t1 (checked at initialization)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="20.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Omega_n" valueReference="21" description="Eq. 55: nominal rotor speed, the frequency of the harmonic flapwise part" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="1.6"/>
    </ScalarVariable>
    <ScalarVariable name="load_radius" valueReference="22" description="Radius from the root along the blade where the scene load and F_ext act; must lie on the blade (checked at initialization)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="29.12" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="update_frames" valueReference="23" description="Update the moving frames of the substructures (Eqs. 41-54)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="frame_update_tol" valueReference="24" description="Update a frame only when its gap max(|u_A|, |u_B|) exceeds this; 0 updates every step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="geometric_stiffness" valueReference="25" description="Include the centrifugal geometric stiffness Kg (Eq. 9)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed0" valueReference="26" description="Initial rotor speed about x1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="azimuth0" valueReference="27" description="Initial rotor azimuth about x1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="n_dof" valueReference="28" description="Number of generalized coordinates integrated, without the Lagrange multipliers (33 for the default fixed-fixed model of Section 5, 132 for its full FE model)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="F_ext.x1" valueReference="29" description="External point force at load_radius, fixed-frame x1 component, added to the scene load; held over the communication step" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext.x2" valueReference="30" description="External point force at load_radius, fixed-frame x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext.x3" valueReference="31" description="External point force at load_radius, fixed-frame x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="root_torque" valueReference="32" description="Torque on the blade root about +x1, the hub&apos;s x1 when hub.theta turns it (a generator torque is negative); held over the communication step" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed_in" valueReference="33" description="Prescribed rotor speed (root_joint = 3 only), linearly interpolated over the communication step from its previous value" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tip.x1" valueReference="34" description="Global tip position, fixed-frame x1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tip.x2" valueReference="35" description="Global tip position, fixed-frame x2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tip.x3" valueReference="36" description="Global tip position, fixed-frame x3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tip.flap" valueReference="37" description="Tip deflection relative to the rigid blade along the root frame&apos;s x1 (flapwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tip.edge" valueReference="38" description="Tip deflection relative to the rigid blade along the root frame&apos;s x2 (edgewise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="root.F1" valueReference="39" description="Force the blade exerts on the hub, fixed-frame x1 (a Lagrange multiplier; about +P1 at t = 20 s in Section 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="root.F2" valueReference="40" description="Force the blade exerts on the hub, fixed-frame x2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="root.F3" valueReference="41" description="Force the blade exerts on the hub, fixed-frame x3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="root.M1" valueReference="42" description="Moment the blade exerts on the hub about the root point, fixed-frame x1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="root.M2" valueReference="43" description="Moment the blade exerts on the hub about the root point, fixed-frame x2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="root.M3" valueReference="44" description="Moment the blade exerts on the hub about the root point, fixed-frame x3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="root.M_flap" valueReference="45" description="Root flapwise bending moment, about the root frame&apos;s x2 axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="root.M_edge" valueReference="46" description="Root edgewise bending moment, about the root frame&apos;s x1 axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="energy.kinetic" valueReference="47" description="Kinetic energy of the blade (and of the hub, hub_inertia)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.strain" valueReference="48" description="Elastic strain energy, summed over the substructures" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="work.external" valueReference="49" description="Work done by the external loads since t = 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.damping" valueReference="50" description="Energy dissipated by structural damping since t = 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.angular_momentum" valueReference="51" description="Angular momentum about the rotor axis through the hub centre (x1 unless hub.x, hub.theta move it), the hub&apos;s included (hub_inertia)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.speed" valueReference="52" description="Rotor speed: the root&apos;s angular velocity about x1 (the hub&apos;s x1 when hub.theta turns it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.azimuth" valueReference="53" description="Rotor azimuth: hinge angle about x1 in the hub&apos;s axes, unwrapped" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="frame1.theta1" valueReference="54" description="Rotation pseudovector of the innermost moving frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="frame1.theta2" valueReference="55" description="Rotation pseudovector of the innermost moving frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="frame1.theta3" valueReference="56" description="Rotation pseudovector of the innermost moving frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="frame1.omega1" valueReference="57" description="Angular velocity of the innermost moving frame, moving-frame component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="frame1.omega2" valueReference="58" description="Angular velocity of the innermost moving frame, moving-frame component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="frame1.omega3" valueReference="59" description="Angular velocity of the innermost moving frame, moving-frame component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="frame1.alpha1" valueReference="60" description="Angular acceleration of the innermost moving frame, moving-frame component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="frame1.alpha2" valueReference="61" description="Angular acceleration of the innermost moving frame, moving-frame component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="frame1.alpha3" valueReference="62" description="Angular acceleration of the innermost moving frame, moving-frame component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="frame2.theta1" valueReference="63" description="Rotation pseudovector of the second moving frame, component 1 (frame1 with one substructure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="frame2.theta2" valueReference="64" description="Rotation pseudovector of the second moving frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="frame2.theta3" valueReference="65" description="Rotation pseudovector of the second moving frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="frame2.omega1" valueReference="66" description="Angular velocity of the second moving frame, moving-frame component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="frame2.omega2" valueReference="67" description="Angular velocity of the second moving frame, moving-frame component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="frame2.omega3" valueReference="68" description="Angular velocity of the second moving frame, moving-frame component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="frame2.alpha1" valueReference="69" description="Angular acceleration of the second moving frame, moving-frame component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="frame2.alpha2" valueReference="70" description="Angular acceleration of the second moving frame, moving-frame component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="frame2.alpha3" valueReference="71" description="Angular acceleration of the second moving frame, moving-frame component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="constraint_residual" valueReference="72" description="Largest constraint residual after the last step (rotation constraints scaled by the blade length)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="frame_gap" valueReference="73" description="Largest frame gap max(|u_A|, |u_B|) after the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="newton_iterations" valueReference="74" description="Newton iterations of the last communication step (all its substeps)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="frame_updates" valueReference="75" description="Frame updates of the last communication step (all its substeps)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="mode_cutoff" valueReference="76" description="Keep the fixed-interface modes below this circular frequency instead of a count (Eq. 26); 0 = off. Setting it together with modes is an error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="reduction_per_substructure" valueReference="77" description="Model per substructure, inner to outer, e.g. &apos;ff,full,fr&apos; (full, ff = fixed-fixed, fr = fixed-free); overrides reduction when set" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="skip_torsion_modes" valueReference="78" description="Leave torsion-dominated fixed-interface modes out of the mode set (the paper&apos;s mode set had no torsional inertia)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="modes_omega" valueReference="79" description="Rotor speed at which the fixed-interface modes are computed (Eq. 56 stiffness); negative (the default -1) means Omega_n with scene_load and |rotor_speed0| without, 0 the standstill modes. A warning is logged when the rotor speed leaves the range where the modes keep the 4 lowest fixed-base frequencies within 1 % of the full FE model&apos;s (estimated as the scene runs). Unused with reduction 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="-1.0"/>
    </ScalarVariable>
    <ScalarVariable name="hub_radius" valueReference="80" description="Distance of the blade root from the rotation axis (a rigid, massless hub); enters the centrifugal terms and Kg. load_radius stays measured from the blade root" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="blade_length" valueReference="81" description="Blade length for OpenFAST blade files given without a BeamDyn primary file; 0 = from the files" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tolerance" valueReference="82" description="Accuracy asked of modes = &apos;auto&apos;: relative RMS error of tip.x1 and root.F1 against the full FE model with the same mesh, dt and alpha; auto keeps, per substructure, the fewest fixed-interface modes whose truncation estimate stays under tolerance / (number of reduced substructures). Unused otherwise (not the fmi2SetupExperiment tolerance)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.01" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="blade.inertia_x1" valueReference="83" description="Rigid inertia of the blade about x1 in its current shape, hub radius included: the angular momentum of a rigid spin at 1 rad/s (a rotor master&apos;s interface Jacobian); no section rotary inertia across the blade (Bernoulli-Euler mass); plus hub_inertia" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="load_stations" valueReference="84" description="Radii of the load stations F_station[i], m from the blade root along the blade: at most 16 numbers, comma or space separated, strictly increasing, each on the blade. Empty: no stations (a nonzero F_station input is then an error)" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="F_station[1].x1" valueReference="85" description="Point force at load station 1 (radius 1 of load_stations), fixed-frame x1 component; held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[1].x2" valueReference="86" description="Point force at load station 1, fixed-frame x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[1].x3" valueReference="87" description="Point force at load station 1, fixed-frame x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[2].x1" valueReference="88" description="Point force at load station 2 (radius 2 of load_stations), fixed-frame x1 component; held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[2].x2" valueReference="89" description="Point force at load station 2, fixed-frame x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[2].x3" valueReference="90" description="Point force at load station 2, fixed-frame x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[3].x1" valueReference="91" description="Point force at load station 3 (radius 3 of load_stations), fixed-frame x1 component; held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[3].x2" valueReference="92" description="Point force at load station 3, fixed-frame x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[3].x3" valueReference="93" description="Point force at load station 3, fixed-frame x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[4].x1" valueReference="94" description="Point force at load station 4 (radius 4 of load_stations), fixed-frame x1 component; held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[4].x2" valueReference="95" description="Point force at load station 4, fixed-frame x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[4].x3" valueReference="96" description="Point force at load station 4, fixed-frame x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[5].x1" valueReference="97" description="Point force at load station 5 (radius 5 of load_stations), fixed-frame x1 component; held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[5].x2" valueReference="98" description="Point force at load station 5, fixed-frame x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[5].x3" valueReference="99" description="Point force at load station 5, fixed-frame x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[6].x1" valueReference="100" description="Point force at load station 6 (radius 6 of load_stations), fixed-frame x1 component; held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[6].x2" valueReference="101" description="Point force at load station 6, fixed-frame x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[6].x3" valueReference="102" description="Point force at load station 6, fixed-frame x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[7].x1" valueReference="103" description="Point force at load station 7 (radius 7 of load_stations), fixed-frame x1 component; held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[7].x2" valueReference="104" description="Point force at load station 7, fixed-frame x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[7].x3" valueReference="105" description="Point force at load station 7, fixed-frame x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[8].x1" valueReference="106" description="Point force at load station 8 (radius 8 of load_stations), fixed-frame x1 component; held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[8].x2" valueReference="107" description="Point force at load station 8, fixed-frame x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[8].x3" valueReference="108" description="Point force at load station 8, fixed-frame x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[9].x1" valueReference="109" description="Point force at load station 9 (radius 9 of load_stations), fixed-frame x1 component; held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[9].x2" valueReference="110" description="Point force at load station 9, fixed-frame x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[9].x3" valueReference="111" description="Point force at load station 9, fixed-frame x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[10].x1" valueReference="112" description="Point force at load station 10 (radius 10 of load_stations), fixed-frame x1 component; held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[10].x2" valueReference="113" description="Point force at load station 10, fixed-frame x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[10].x3" valueReference="114" description="Point force at load station 10, fixed-frame x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[11].x1" valueReference="115" description="Point force at load station 11 (radius 11 of load_stations), fixed-frame x1 component; held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[11].x2" valueReference="116" description="Point force at load station 11, fixed-frame x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[11].x3" valueReference="117" description="Point force at load station 11, fixed-frame x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[12].x1" valueReference="118" description="Point force at load station 12 (radius 12 of load_stations), fixed-frame x1 component; held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[12].x2" valueReference="119" description="Point force at load station 12, fixed-frame x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[12].x3" valueReference="120" description="Point force at load station 12, fixed-frame x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[13].x1" valueReference="121" description="Point force at load station 13 (radius 13 of load_stations), fixed-frame x1 component; held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[13].x2" valueReference="122" description="Point force at load station 13, fixed-frame x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[13].x3" valueReference="123" description="Point force at load station 13, fixed-frame x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[14].x1" valueReference="124" description="Point force at load station 14 (radius 14 of load_stations), fixed-frame x1 component; held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[14].x2" valueReference="125" description="Point force at load station 14, fixed-frame x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[14].x3" valueReference="126" description="Point force at load station 14, fixed-frame x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[15].x1" valueReference="127" description="Point force at load station 15 (radius 15 of load_stations), fixed-frame x1 component; held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[15].x2" valueReference="128" description="Point force at load station 15, fixed-frame x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[15].x3" valueReference="129" description="Point force at load station 15, fixed-frame x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[16].x1" valueReference="130" description="Point force at load station 16 (radius 16 of load_stations), fixed-frame x1 component; held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[16].x2" valueReference="131" description="Point force at load station 16, fixed-frame x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[16].x3" valueReference="132" description="Point force at load station 16, fixed-frame x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch" valueReference="133" description="Pitch of the blade about its own axis (the root x3) at the root joint: the root is held at R_hub * R_x3(pitch). Linearly interpolated over the communication step from its previous value; the value set before the first step is the initial pitch" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="hub_inertia" valueReference="134" description="Inertia of a rigid hub about x1 that turns with the blade root on the hinge (root_joint = 1 only; an error with the clamped or driven root, whose hub motion is prescribed); included in energy.kinetic, rotor.angular_momentum and blade.inertia_x1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="hub.x1" valueReference="135" description="Prescribed hub centre (the hinge point), fixed-frame x1 component: the root rows hold the blade to it. Linearly interpolated over the communication step from its previous value; the value set before the first step is the initial position (the blade starts there, undeformed)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="hub.x2" valueReference="136" description="Prescribed hub centre, fixed-frame x2 component" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="hub.x3" valueReference="137" description="Prescribed hub centre, fixed-frame x3 component" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="hub.theta1" valueReference="138" description="Prescribed hub rotation vector, fixed-frame component 1: R_hub = exp(theta~) turns the hub (its x1 is the rotor axis) before the azimuth and pitch, so the root is held at R_hub * R_x1(psi) * R_x3(pitch). Interpolated like hub.x1; rotor.speed, rotor.azimuth, rotor.angular_momentum, blade.inertia_x1 and root_torque refer to the turned axis. Not with hub_inertia &gt; 0" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="hub.theta2" valueReference="139" description="Prescribed hub rotation vector, fixed-frame component 2" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="hub.theta3" valueReference="140" description="Prescribed hub rotation vector, fixed-frame component 3" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="integrator" valueReference="141" description="Time integrator: 0 the paper&apos;s Newmark with numerical damping alpha (Eq. 39); 1 generalized-alpha (Chung &amp; Hulbert 1993, in Arnold &amp; Bruls&apos; 2007 form for constrained systems) with rho_inf: second order, with the multipliers (root loads) converging at second order too for rho_inf &lt; 1" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="rho_inf" valueReference="142" description="Spectral radius of generalized-alpha at infinite frequency (integrator = 1): 1 is the trapezoidal rule (Newmark with alpha = 0), 0 damps the highest frequencies out in one step; (1 - alpha)/(1 + alpha) damps them as Newmark with alpha does (0.852 for alpha = 0.08). Unused with integrator = 0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.852" min="0.0" max="1.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="84"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="29"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="84"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
