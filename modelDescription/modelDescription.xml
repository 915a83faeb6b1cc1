<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="flexblade" guid="{19ec873d-7465-d090-29a9-1313f04f9865}" description="Flexible wind-turbine blade (Holm-Jorgensen &amp; Nielsen CMS multibody method), nonlinear Newmark integration with moving frames; the Section 5 scene is the default" version="0.2.0" generationTool="flexblade fmu-build" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="flexblade" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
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
    <ScalarVariable name="root.M_flap" valueReference="45" description="Root flapwise bending moment: the moment the blade exerts on the hub, about the root frame&apos;s x2 axis (towards the trailing edge; the pitched, coned blade&apos;s). OpenFAST&apos;s RootMyb" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="root.M_edge" valueReference="46" description="Root edgewise bending moment: minus the moment the blade exerts on the hub about the root frame&apos;s x1 axis (downwind at zero pitch; the pitched, coned blade&apos;s). OpenFAST&apos;s RootMxb with the opposite sign" causality="output" variability="continuous" initial="calculated">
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
    <ScalarVariable name="load_stations" valueReference="84" description="Radii of the load stations, m from the blade root along the blade: at most 32 numbers, comma or space separated, strictly increasing, each on the blade. Station i takes the inputs F_station[i] and M_station[i] and reports its motion in station[i].*. Empty: no stations (a nonzero F_station or M_station input is then an error)" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="F_station[1].x1" valueReference="85" description="Point force at load station 1 (radius 1 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[1].x2" valueReference="86" description="Point force at load station 1, x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[1].x3" valueReference="87" description="Point force at load station 1, x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[2].x1" valueReference="88" description="Point force at load station 2 (radius 2 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[2].x2" valueReference="89" description="Point force at load station 2, x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[2].x3" valueReference="90" description="Point force at load station 2, x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[3].x1" valueReference="91" description="Point force at load station 3 (radius 3 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[3].x2" valueReference="92" description="Point force at load station 3, x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[3].x3" valueReference="93" description="Point force at load station 3, x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[4].x1" valueReference="94" description="Point force at load station 4 (radius 4 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[4].x2" valueReference="95" description="Point force at load station 4, x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[4].x3" valueReference="96" description="Point force at load station 4, x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[5].x1" valueReference="97" description="Point force at load station 5 (radius 5 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[5].x2" valueReference="98" description="Point force at load station 5, x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[5].x3" valueReference="99" description="Point force at load station 5, x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[6].x1" valueReference="100" description="Point force at load station 6 (radius 6 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[6].x2" valueReference="101" description="Point force at load station 6, x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[6].x3" valueReference="102" description="Point force at load station 6, x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[7].x1" valueReference="103" description="Point force at load station 7 (radius 7 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[7].x2" valueReference="104" description="Point force at load station 7, x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[7].x3" valueReference="105" description="Point force at load station 7, x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[8].x1" valueReference="106" description="Point force at load station 8 (radius 8 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[8].x2" valueReference="107" description="Point force at load station 8, x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[8].x3" valueReference="108" description="Point force at load station 8, x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[9].x1" valueReference="109" description="Point force at load station 9 (radius 9 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[9].x2" valueReference="110" description="Point force at load station 9, x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[9].x3" valueReference="111" description="Point force at load station 9, x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[10].x1" valueReference="112" description="Point force at load station 10 (radius 10 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[10].x2" valueReference="113" description="Point force at load station 10, x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[10].x3" valueReference="114" description="Point force at load station 10, x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[11].x1" valueReference="115" description="Point force at load station 11 (radius 11 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[11].x2" valueReference="116" description="Point force at load station 11, x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[11].x3" valueReference="117" description="Point force at load station 11, x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[12].x1" valueReference="118" description="Point force at load station 12 (radius 12 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[12].x2" valueReference="119" description="Point force at load station 12, x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[12].x3" valueReference="120" description="Point force at load station 12, x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[13].x1" valueReference="121" description="Point force at load station 13 (radius 13 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[13].x2" valueReference="122" description="Point force at load station 13, x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[13].x3" valueReference="123" description="Point force at load station 13, x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[14].x1" valueReference="124" description="Point force at load station 14 (radius 14 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[14].x2" valueReference="125" description="Point force at load station 14, x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[14].x3" valueReference="126" description="Point force at load station 14, x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[15].x1" valueReference="127" description="Point force at load station 15 (radius 15 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[15].x2" valueReference="128" description="Point force at load station 15, x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[15].x3" valueReference="129" description="Point force at load station 15, x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[16].x1" valueReference="130" description="Point force at load station 16 (radius 16 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[16].x2" valueReference="131" description="Point force at load station 16, x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[16].x3" valueReference="132" description="Point force at load station 16, x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch" valueReference="133" description="Pitch of the blade about its own axis (the root x3) at the root joint: the root is held at R_hub * R_x1(psi) * R_x2(precone) * R_x3(pitch). Linearly interpolated over the communication step from its previous value; the value set before the first step is the initial pitch" causality="input" variability="continuous">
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
    <ScalarVariable name="hub.theta1" valueReference="138" description="Prescribed hub rotation vector, fixed-frame component 1: R_hub = exp(theta~) turns the hub (its x1 is the rotor axis) before the azimuth and pitch, so the root is held at R_hub * R_x1(psi) * R_x2(precone) * R_x3(pitch). Interpolated like hub.x1; rotor.speed, rotor.azimuth, rotor.angular_momentum, blade.inertia_x1 and root_torque refer to the turned axis. Not with hub_inertia &gt; 0" causality="input" variability="continuous">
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
    <ScalarVariable name="station_load_frame" valueReference="143" description="Components of F_station and M_station: 0 fixed frame (dead loads; what AeroDyn&apos;s load mesh gives); 1 the station&apos;s blade frame (the root frame turned by the elastic rotation at the station, no pretwist): follower loads that turn with the section, as a blade-element code gives them, their load stiffness in the Newton matrix" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="precone" valueReference="144" description="Precone beta of the blade, acting in the hub&apos;s frame before pitch: the root is held at R_hub * R_x1(psi) * R_x2(precone) * R_x3(pitch), so positive precone moves the tip towards +x1 (downwind; the NREL 5-MW rotor has -2.5 deg = -0.0436 rad). hub_radius is measured along the coned blade axis (ElastoDyn&apos;s HubRad); the centrifugal terms and Kg follow from the coned geometry" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0" min="-0.35" max="0.35"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[17].x1" valueReference="145" description="Point force at load station 17 (radius 17 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[17].x2" valueReference="146" description="Point force at load station 17, x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[17].x3" valueReference="147" description="Point force at load station 17, x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[18].x1" valueReference="148" description="Point force at load station 18 (radius 18 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[18].x2" valueReference="149" description="Point force at load station 18, x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[18].x3" valueReference="150" description="Point force at load station 18, x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[19].x1" valueReference="151" description="Point force at load station 19 (radius 19 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[19].x2" valueReference="152" description="Point force at load station 19, x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[19].x3" valueReference="153" description="Point force at load station 19, x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[20].x1" valueReference="154" description="Point force at load station 20 (radius 20 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[20].x2" valueReference="155" description="Point force at load station 20, x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[20].x3" valueReference="156" description="Point force at load station 20, x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[21].x1" valueReference="157" description="Point force at load station 21 (radius 21 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[21].x2" valueReference="158" description="Point force at load station 21, x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[21].x3" valueReference="159" description="Point force at load station 21, x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[22].x1" valueReference="160" description="Point force at load station 22 (radius 22 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[22].x2" valueReference="161" description="Point force at load station 22, x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[22].x3" valueReference="162" description="Point force at load station 22, x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[23].x1" valueReference="163" description="Point force at load station 23 (radius 23 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[23].x2" valueReference="164" description="Point force at load station 23, x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[23].x3" valueReference="165" description="Point force at load station 23, x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[24].x1" valueReference="166" description="Point force at load station 24 (radius 24 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[24].x2" valueReference="167" description="Point force at load station 24, x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[24].x3" valueReference="168" description="Point force at load station 24, x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[25].x1" valueReference="169" description="Point force at load station 25 (radius 25 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[25].x2" valueReference="170" description="Point force at load station 25, x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[25].x3" valueReference="171" description="Point force at load station 25, x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[26].x1" valueReference="172" description="Point force at load station 26 (radius 26 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[26].x2" valueReference="173" description="Point force at load station 26, x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[26].x3" valueReference="174" description="Point force at load station 26, x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[27].x1" valueReference="175" description="Point force at load station 27 (radius 27 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[27].x2" valueReference="176" description="Point force at load station 27, x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[27].x3" valueReference="177" description="Point force at load station 27, x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[28].x1" valueReference="178" description="Point force at load station 28 (radius 28 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[28].x2" valueReference="179" description="Point force at load station 28, x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[28].x3" valueReference="180" description="Point force at load station 28, x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[29].x1" valueReference="181" description="Point force at load station 29 (radius 29 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[29].x2" valueReference="182" description="Point force at load station 29, x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[29].x3" valueReference="183" description="Point force at load station 29, x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[30].x1" valueReference="184" description="Point force at load station 30 (radius 30 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[30].x2" valueReference="185" description="Point force at load station 30, x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[30].x3" valueReference="186" description="Point force at load station 30, x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[31].x1" valueReference="187" description="Point force at load station 31 (radius 31 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[31].x2" valueReference="188" description="Point force at load station 31, x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[31].x3" valueReference="189" description="Point force at load station 31, x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[32].x1" valueReference="190" description="Point force at load station 32 (radius 32 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1); held over the communication step; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[32].x2" valueReference="191" description="Point force at load station 32, x2 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_station[32].x3" valueReference="192" description="Point force at load station 32, x3 component" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[1].x1" valueReference="193" description="Point moment at load station 1 (radius 1 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1: a pitching moment about the blade axis is x3); held over the communication step; its work is in work.external; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[1].x2" valueReference="194" description="Point moment at load station 1, x2 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[1].x3" valueReference="195" description="Point moment at load station 1, x3 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[2].x1" valueReference="196" description="Point moment at load station 2 (radius 2 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1: a pitching moment about the blade axis is x3); held over the communication step; its work is in work.external; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[2].x2" valueReference="197" description="Point moment at load station 2, x2 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[2].x3" valueReference="198" description="Point moment at load station 2, x3 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[3].x1" valueReference="199" description="Point moment at load station 3 (radius 3 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1: a pitching moment about the blade axis is x3); held over the communication step; its work is in work.external; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[3].x2" valueReference="200" description="Point moment at load station 3, x2 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[3].x3" valueReference="201" description="Point moment at load station 3, x3 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[4].x1" valueReference="202" description="Point moment at load station 4 (radius 4 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1: a pitching moment about the blade axis is x3); held over the communication step; its work is in work.external; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[4].x2" valueReference="203" description="Point moment at load station 4, x2 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[4].x3" valueReference="204" description="Point moment at load station 4, x3 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[5].x1" valueReference="205" description="Point moment at load station 5 (radius 5 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1: a pitching moment about the blade axis is x3); held over the communication step; its work is in work.external; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[5].x2" valueReference="206" description="Point moment at load station 5, x2 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[5].x3" valueReference="207" description="Point moment at load station 5, x3 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[6].x1" valueReference="208" description="Point moment at load station 6 (radius 6 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1: a pitching moment about the blade axis is x3); held over the communication step; its work is in work.external; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[6].x2" valueReference="209" description="Point moment at load station 6, x2 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[6].x3" valueReference="210" description="Point moment at load station 6, x3 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[7].x1" valueReference="211" description="Point moment at load station 7 (radius 7 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1: a pitching moment about the blade axis is x3); held over the communication step; its work is in work.external; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[7].x2" valueReference="212" description="Point moment at load station 7, x2 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[7].x3" valueReference="213" description="Point moment at load station 7, x3 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[8].x1" valueReference="214" description="Point moment at load station 8 (radius 8 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1: a pitching moment about the blade axis is x3); held over the communication step; its work is in work.external; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[8].x2" valueReference="215" description="Point moment at load station 8, x2 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[8].x3" valueReference="216" description="Point moment at load station 8, x3 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[9].x1" valueReference="217" description="Point moment at load station 9 (radius 9 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1: a pitching moment about the blade axis is x3); held over the communication step; its work is in work.external; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[9].x2" valueReference="218" description="Point moment at load station 9, x2 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[9].x3" valueReference="219" description="Point moment at load station 9, x3 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[10].x1" valueReference="220" description="Point moment at load station 10 (radius 10 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1: a pitching moment about the blade axis is x3); held over the communication step; its work is in work.external; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[10].x2" valueReference="221" description="Point moment at load station 10, x2 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[10].x3" valueReference="222" description="Point moment at load station 10, x3 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[11].x1" valueReference="223" description="Point moment at load station 11 (radius 11 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1: a pitching moment about the blade axis is x3); held over the communication step; its work is in work.external; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[11].x2" valueReference="224" description="Point moment at load station 11, x2 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[11].x3" valueReference="225" description="Point moment at load station 11, x3 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[12].x1" valueReference="226" description="Point moment at load station 12 (radius 12 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1: a pitching moment about the blade axis is x3); held over the communication step; its work is in work.external; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[12].x2" valueReference="227" description="Point moment at load station 12, x2 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[12].x3" valueReference="228" description="Point moment at load station 12, x3 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[13].x1" valueReference="229" description="Point moment at load station 13 (radius 13 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1: a pitching moment about the blade axis is x3); held over the communication step; its work is in work.external; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[13].x2" valueReference="230" description="Point moment at load station 13, x2 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[13].x3" valueReference="231" description="Point moment at load station 13, x3 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[14].x1" valueReference="232" description="Point moment at load station 14 (radius 14 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1: a pitching moment about the blade axis is x3); held over the communication step; its work is in work.external; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[14].x2" valueReference="233" description="Point moment at load station 14, x2 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[14].x3" valueReference="234" description="Point moment at load station 14, x3 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[15].x1" valueReference="235" description="Point moment at load station 15 (radius 15 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1: a pitching moment about the blade axis is x3); held over the communication step; its work is in work.external; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[15].x2" valueReference="236" description="Point moment at load station 15, x2 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[15].x3" valueReference="237" description="Point moment at load station 15, x3 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[16].x1" valueReference="238" description="Point moment at load station 16 (radius 16 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1: a pitching moment about the blade axis is x3); held over the communication step; its work is in work.external; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[16].x2" valueReference="239" description="Point moment at load station 16, x2 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[16].x3" valueReference="240" description="Point moment at load station 16, x3 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[17].x1" valueReference="241" description="Point moment at load station 17 (radius 17 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1: a pitching moment about the blade axis is x3); held over the communication step; its work is in work.external; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[17].x2" valueReference="242" description="Point moment at load station 17, x2 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[17].x3" valueReference="243" description="Point moment at load station 17, x3 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[18].x1" valueReference="244" description="Point moment at load station 18 (radius 18 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1: a pitching moment about the blade axis is x3); held over the communication step; its work is in work.external; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[18].x2" valueReference="245" description="Point moment at load station 18, x2 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[18].x3" valueReference="246" description="Point moment at load station 18, x3 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[19].x1" valueReference="247" description="Point moment at load station 19 (radius 19 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1: a pitching moment about the blade axis is x3); held over the communication step; its work is in work.external; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[19].x2" valueReference="248" description="Point moment at load station 19, x2 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[19].x3" valueReference="249" description="Point moment at load station 19, x3 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[20].x1" valueReference="250" description="Point moment at load station 20 (radius 20 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1: a pitching moment about the blade axis is x3); held over the communication step; its work is in work.external; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[20].x2" valueReference="251" description="Point moment at load station 20, x2 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[20].x3" valueReference="252" description="Point moment at load station 20, x3 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[21].x1" valueReference="253" description="Point moment at load station 21 (radius 21 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1: a pitching moment about the blade axis is x3); held over the communication step; its work is in work.external; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[21].x2" valueReference="254" description="Point moment at load station 21, x2 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[21].x3" valueReference="255" description="Point moment at load station 21, x3 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[22].x1" valueReference="256" description="Point moment at load station 22 (radius 22 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1: a pitching moment about the blade axis is x3); held over the communication step; its work is in work.external; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[22].x2" valueReference="257" description="Point moment at load station 22, x2 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[22].x3" valueReference="258" description="Point moment at load station 22, x3 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[23].x1" valueReference="259" description="Point moment at load station 23 (radius 23 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1: a pitching moment about the blade axis is x3); held over the communication step; its work is in work.external; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[23].x2" valueReference="260" description="Point moment at load station 23, x2 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[23].x3" valueReference="261" description="Point moment at load station 23, x3 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[24].x1" valueReference="262" description="Point moment at load station 24 (radius 24 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1: a pitching moment about the blade axis is x3); held over the communication step; its work is in work.external; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[24].x2" valueReference="263" description="Point moment at load station 24, x2 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[24].x3" valueReference="264" description="Point moment at load station 24, x3 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[25].x1" valueReference="265" description="Point moment at load station 25 (radius 25 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1: a pitching moment about the blade axis is x3); held over the communication step; its work is in work.external; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[25].x2" valueReference="266" description="Point moment at load station 25, x2 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[25].x3" valueReference="267" description="Point moment at load station 25, x3 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[26].x1" valueReference="268" description="Point moment at load station 26 (radius 26 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1: a pitching moment about the blade axis is x3); held over the communication step; its work is in work.external; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[26].x2" valueReference="269" description="Point moment at load station 26, x2 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[26].x3" valueReference="270" description="Point moment at load station 26, x3 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[27].x1" valueReference="271" description="Point moment at load station 27 (radius 27 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1: a pitching moment about the blade axis is x3); held over the communication step; its work is in work.external; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[27].x2" valueReference="272" description="Point moment at load station 27, x2 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[27].x3" valueReference="273" description="Point moment at load station 27, x3 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[28].x1" valueReference="274" description="Point moment at load station 28 (radius 28 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1: a pitching moment about the blade axis is x3); held over the communication step; its work is in work.external; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[28].x2" valueReference="275" description="Point moment at load station 28, x2 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[28].x3" valueReference="276" description="Point moment at load station 28, x3 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[29].x1" valueReference="277" description="Point moment at load station 29 (radius 29 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1: a pitching moment about the blade axis is x3); held over the communication step; its work is in work.external; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[29].x2" valueReference="278" description="Point moment at load station 29, x2 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[29].x3" valueReference="279" description="Point moment at load station 29, x3 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[30].x1" valueReference="280" description="Point moment at load station 30 (radius 30 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1: a pitching moment about the blade axis is x3); held over the communication step; its work is in work.external; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[30].x2" valueReference="281" description="Point moment at load station 30, x2 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[30].x3" valueReference="282" description="Point moment at load station 30, x3 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[31].x1" valueReference="283" description="Point moment at load station 31 (radius 31 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1: a pitching moment about the blade axis is x3); held over the communication step; its work is in work.external; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[31].x2" valueReference="284" description="Point moment at load station 31, x2 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[31].x3" valueReference="285" description="Point moment at load station 31, x3 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[32].x1" valueReference="286" description="Point moment at load station 32 (radius 32 of load_stations), x1 component (fixed frame, or the station&apos;s blade frame with station_load_frame = 1: a pitching moment about the blade axis is x3); held over the communication step; its work is in work.external; nonzero at an unused station is an error" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[32].x2" valueReference="287" description="Point moment at load station 32, x2 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M_station[32].x3" valueReference="288" description="Point moment at load station 32, x3 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="station[1].x1" valueReference="289" description="Position of load station 1 on the deformed blade axis, fixed-frame x1 component (the shape functions at the station&apos;s radius applied to the nodal values, the same that distribute its loads); 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[1].x2" valueReference="290" description="Position of load station 1, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[1].x3" valueReference="291" description="Position of load station 1, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[1].v1" valueReference="292" description="Velocity of load station 1, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[1].v2" valueReference="293" description="Velocity of load station 1, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[1].v3" valueReference="294" description="Velocity of load station 1, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[1].dcm11" valueReference="295" description="Orientation of load station 1&apos;s blade frame (the root frame turned by the elastic rotation there, no pretwist) as a direction-cosine matrix, dcm = R^T: row k is the frame&apos;s axis k in fixed-frame components (OpenFAST&apos;s mesh Orientation); entry (1,1). All 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[1].dcm12" valueReference="296" description="Orientation of load station 1, dcm entry (1,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[1].dcm13" valueReference="297" description="Orientation of load station 1, dcm entry (1,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[1].dcm21" valueReference="298" description="Orientation of load station 1, dcm entry (2,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[1].dcm22" valueReference="299" description="Orientation of load station 1, dcm entry (2,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[1].dcm23" valueReference="300" description="Orientation of load station 1, dcm entry (2,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[1].dcm31" valueReference="301" description="Orientation of load station 1, dcm entry (3,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[1].dcm32" valueReference="302" description="Orientation of load station 1, dcm entry (3,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[1].dcm33" valueReference="303" description="Orientation of load station 1, dcm entry (3,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[1].omega1" valueReference="304" description="Angular velocity of load station 1&apos;s blade frame, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[1].omega2" valueReference="305" description="Angular velocity of load station 1, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[1].omega3" valueReference="306" description="Angular velocity of load station 1, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[2].x1" valueReference="307" description="Position of load station 2 on the deformed blade axis, fixed-frame x1 component (the shape functions at the station&apos;s radius applied to the nodal values, the same that distribute its loads); 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[2].x2" valueReference="308" description="Position of load station 2, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[2].x3" valueReference="309" description="Position of load station 2, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[2].v1" valueReference="310" description="Velocity of load station 2, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[2].v2" valueReference="311" description="Velocity of load station 2, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[2].v3" valueReference="312" description="Velocity of load station 2, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[2].dcm11" valueReference="313" description="Orientation of load station 2&apos;s blade frame (the root frame turned by the elastic rotation there, no pretwist) as a direction-cosine matrix, dcm = R^T: row k is the frame&apos;s axis k in fixed-frame components (OpenFAST&apos;s mesh Orientation); entry (1,1). All 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[2].dcm12" valueReference="314" description="Orientation of load station 2, dcm entry (1,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[2].dcm13" valueReference="315" description="Orientation of load station 2, dcm entry (1,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[2].dcm21" valueReference="316" description="Orientation of load station 2, dcm entry (2,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[2].dcm22" valueReference="317" description="Orientation of load station 2, dcm entry (2,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[2].dcm23" valueReference="318" description="Orientation of load station 2, dcm entry (2,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[2].dcm31" valueReference="319" description="Orientation of load station 2, dcm entry (3,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[2].dcm32" valueReference="320" description="Orientation of load station 2, dcm entry (3,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[2].dcm33" valueReference="321" description="Orientation of load station 2, dcm entry (3,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[2].omega1" valueReference="322" description="Angular velocity of load station 2&apos;s blade frame, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[2].omega2" valueReference="323" description="Angular velocity of load station 2, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[2].omega3" valueReference="324" description="Angular velocity of load station 2, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[3].x1" valueReference="325" description="Position of load station 3 on the deformed blade axis, fixed-frame x1 component (the shape functions at the station&apos;s radius applied to the nodal values, the same that distribute its loads); 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[3].x2" valueReference="326" description="Position of load station 3, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[3].x3" valueReference="327" description="Position of load station 3, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[3].v1" valueReference="328" description="Velocity of load station 3, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[3].v2" valueReference="329" description="Velocity of load station 3, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[3].v3" valueReference="330" description="Velocity of load station 3, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[3].dcm11" valueReference="331" description="Orientation of load station 3&apos;s blade frame (the root frame turned by the elastic rotation there, no pretwist) as a direction-cosine matrix, dcm = R^T: row k is the frame&apos;s axis k in fixed-frame components (OpenFAST&apos;s mesh Orientation); entry (1,1). All 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[3].dcm12" valueReference="332" description="Orientation of load station 3, dcm entry (1,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[3].dcm13" valueReference="333" description="Orientation of load station 3, dcm entry (1,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[3].dcm21" valueReference="334" description="Orientation of load station 3, dcm entry (2,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[3].dcm22" valueReference="335" description="Orientation of load station 3, dcm entry (2,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[3].dcm23" valueReference="336" description="Orientation of load station 3, dcm entry (2,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[3].dcm31" valueReference="337" description="Orientation of load station 3, dcm entry (3,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[3].dcm32" valueReference="338" description="Orientation of load station 3, dcm entry (3,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[3].dcm33" valueReference="339" description="Orientation of load station 3, dcm entry (3,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[3].omega1" valueReference="340" description="Angular velocity of load station 3&apos;s blade frame, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[3].omega2" valueReference="341" description="Angular velocity of load station 3, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[3].omega3" valueReference="342" description="Angular velocity of load station 3, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[4].x1" valueReference="343" description="Position of load station 4 on the deformed blade axis, fixed-frame x1 component (the shape functions at the station&apos;s radius applied to the nodal values, the same that distribute its loads); 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[4].x2" valueReference="344" description="Position of load station 4, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[4].x3" valueReference="345" description="Position of load station 4, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[4].v1" valueReference="346" description="Velocity of load station 4, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[4].v2" valueReference="347" description="Velocity of load station 4, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[4].v3" valueReference="348" description="Velocity of load station 4, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[4].dcm11" valueReference="349" description="Orientation of load station 4&apos;s blade frame (the root frame turned by the elastic rotation there, no pretwist) as a direction-cosine matrix, dcm = R^T: row k is the frame&apos;s axis k in fixed-frame components (OpenFAST&apos;s mesh Orientation); entry (1,1). All 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[4].dcm12" valueReference="350" description="Orientation of load station 4, dcm entry (1,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[4].dcm13" valueReference="351" description="Orientation of load station 4, dcm entry (1,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[4].dcm21" valueReference="352" description="Orientation of load station 4, dcm entry (2,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[4].dcm22" valueReference="353" description="Orientation of load station 4, dcm entry (2,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[4].dcm23" valueReference="354" description="Orientation of load station 4, dcm entry (2,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[4].dcm31" valueReference="355" description="Orientation of load station 4, dcm entry (3,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[4].dcm32" valueReference="356" description="Orientation of load station 4, dcm entry (3,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[4].dcm33" valueReference="357" description="Orientation of load station 4, dcm entry (3,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[4].omega1" valueReference="358" description="Angular velocity of load station 4&apos;s blade frame, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[4].omega2" valueReference="359" description="Angular velocity of load station 4, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[4].omega3" valueReference="360" description="Angular velocity of load station 4, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[5].x1" valueReference="361" description="Position of load station 5 on the deformed blade axis, fixed-frame x1 component (the shape functions at the station&apos;s radius applied to the nodal values, the same that distribute its loads); 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[5].x2" valueReference="362" description="Position of load station 5, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[5].x3" valueReference="363" description="Position of load station 5, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[5].v1" valueReference="364" description="Velocity of load station 5, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[5].v2" valueReference="365" description="Velocity of load station 5, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[5].v3" valueReference="366" description="Velocity of load station 5, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[5].dcm11" valueReference="367" description="Orientation of load station 5&apos;s blade frame (the root frame turned by the elastic rotation there, no pretwist) as a direction-cosine matrix, dcm = R^T: row k is the frame&apos;s axis k in fixed-frame components (OpenFAST&apos;s mesh Orientation); entry (1,1). All 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[5].dcm12" valueReference="368" description="Orientation of load station 5, dcm entry (1,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[5].dcm13" valueReference="369" description="Orientation of load station 5, dcm entry (1,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[5].dcm21" valueReference="370" description="Orientation of load station 5, dcm entry (2,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[5].dcm22" valueReference="371" description="Orientation of load station 5, dcm entry (2,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[5].dcm23" valueReference="372" description="Orientation of load station 5, dcm entry (2,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[5].dcm31" valueReference="373" description="Orientation of load station 5, dcm entry (3,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[5].dcm32" valueReference="374" description="Orientation of load station 5, dcm entry (3,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[5].dcm33" valueReference="375" description="Orientation of load station 5, dcm entry (3,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[5].omega1" valueReference="376" description="Angular velocity of load station 5&apos;s blade frame, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[5].omega2" valueReference="377" description="Angular velocity of load station 5, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[5].omega3" valueReference="378" description="Angular velocity of load station 5, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[6].x1" valueReference="379" description="Position of load station 6 on the deformed blade axis, fixed-frame x1 component (the shape functions at the station&apos;s radius applied to the nodal values, the same that distribute its loads); 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[6].x2" valueReference="380" description="Position of load station 6, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[6].x3" valueReference="381" description="Position of load station 6, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[6].v1" valueReference="382" description="Velocity of load station 6, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[6].v2" valueReference="383" description="Velocity of load station 6, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[6].v3" valueReference="384" description="Velocity of load station 6, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[6].dcm11" valueReference="385" description="Orientation of load station 6&apos;s blade frame (the root frame turned by the elastic rotation there, no pretwist) as a direction-cosine matrix, dcm = R^T: row k is the frame&apos;s axis k in fixed-frame components (OpenFAST&apos;s mesh Orientation); entry (1,1). All 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[6].dcm12" valueReference="386" description="Orientation of load station 6, dcm entry (1,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[6].dcm13" valueReference="387" description="Orientation of load station 6, dcm entry (1,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[6].dcm21" valueReference="388" description="Orientation of load station 6, dcm entry (2,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[6].dcm22" valueReference="389" description="Orientation of load station 6, dcm entry (2,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[6].dcm23" valueReference="390" description="Orientation of load station 6, dcm entry (2,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[6].dcm31" valueReference="391" description="Orientation of load station 6, dcm entry (3,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[6].dcm32" valueReference="392" description="Orientation of load station 6, dcm entry (3,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[6].dcm33" valueReference="393" description="Orientation of load station 6, dcm entry (3,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[6].omega1" valueReference="394" description="Angular velocity of load station 6&apos;s blade frame, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[6].omega2" valueReference="395" description="Angular velocity of load station 6, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[6].omega3" valueReference="396" description="Angular velocity of load station 6, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[7].x1" valueReference="397" description="Position of load station 7 on the deformed blade axis, fixed-frame x1 component (the shape functions at the station&apos;s radius applied to the nodal values, the same that distribute its loads); 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[7].x2" valueReference="398" description="Position of load station 7, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[7].x3" valueReference="399" description="Position of load station 7, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[7].v1" valueReference="400" description="Velocity of load station 7, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[7].v2" valueReference="401" description="Velocity of load station 7, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[7].v3" valueReference="402" description="Velocity of load station 7, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[7].dcm11" valueReference="403" description="Orientation of load station 7&apos;s blade frame (the root frame turned by the elastic rotation there, no pretwist) as a direction-cosine matrix, dcm = R^T: row k is the frame&apos;s axis k in fixed-frame components (OpenFAST&apos;s mesh Orientation); entry (1,1). All 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[7].dcm12" valueReference="404" description="Orientation of load station 7, dcm entry (1,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[7].dcm13" valueReference="405" description="Orientation of load station 7, dcm entry (1,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[7].dcm21" valueReference="406" description="Orientation of load station 7, dcm entry (2,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[7].dcm22" valueReference="407" description="Orientation of load station 7, dcm entry (2,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[7].dcm23" valueReference="408" description="Orientation of load station 7, dcm entry (2,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[7].dcm31" valueReference="409" description="Orientation of load station 7, dcm entry (3,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[7].dcm32" valueReference="410" description="Orientation of load station 7, dcm entry (3,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[7].dcm33" valueReference="411" description="Orientation of load station 7, dcm entry (3,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[7].omega1" valueReference="412" description="Angular velocity of load station 7&apos;s blade frame, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[7].omega2" valueReference="413" description="Angular velocity of load station 7, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[7].omega3" valueReference="414" description="Angular velocity of load station 7, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[8].x1" valueReference="415" description="Position of load station 8 on the deformed blade axis, fixed-frame x1 component (the shape functions at the station&apos;s radius applied to the nodal values, the same that distribute its loads); 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[8].x2" valueReference="416" description="Position of load station 8, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[8].x3" valueReference="417" description="Position of load station 8, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[8].v1" valueReference="418" description="Velocity of load station 8, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[8].v2" valueReference="419" description="Velocity of load station 8, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[8].v3" valueReference="420" description="Velocity of load station 8, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[8].dcm11" valueReference="421" description="Orientation of load station 8&apos;s blade frame (the root frame turned by the elastic rotation there, no pretwist) as a direction-cosine matrix, dcm = R^T: row k is the frame&apos;s axis k in fixed-frame components (OpenFAST&apos;s mesh Orientation); entry (1,1). All 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[8].dcm12" valueReference="422" description="Orientation of load station 8, dcm entry (1,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[8].dcm13" valueReference="423" description="Orientation of load station 8, dcm entry (1,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[8].dcm21" valueReference="424" description="Orientation of load station 8, dcm entry (2,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[8].dcm22" valueReference="425" description="Orientation of load station 8, dcm entry (2,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[8].dcm23" valueReference="426" description="Orientation of load station 8, dcm entry (2,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[8].dcm31" valueReference="427" description="Orientation of load station 8, dcm entry (3,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[8].dcm32" valueReference="428" description="Orientation of load station 8, dcm entry (3,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[8].dcm33" valueReference="429" description="Orientation of load station 8, dcm entry (3,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[8].omega1" valueReference="430" description="Angular velocity of load station 8&apos;s blade frame, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[8].omega2" valueReference="431" description="Angular velocity of load station 8, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[8].omega3" valueReference="432" description="Angular velocity of load station 8, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[9].x1" valueReference="433" description="Position of load station 9 on the deformed blade axis, fixed-frame x1 component (the shape functions at the station&apos;s radius applied to the nodal values, the same that distribute its loads); 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[9].x2" valueReference="434" description="Position of load station 9, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[9].x3" valueReference="435" description="Position of load station 9, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[9].v1" valueReference="436" description="Velocity of load station 9, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[9].v2" valueReference="437" description="Velocity of load station 9, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[9].v3" valueReference="438" description="Velocity of load station 9, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[9].dcm11" valueReference="439" description="Orientation of load station 9&apos;s blade frame (the root frame turned by the elastic rotation there, no pretwist) as a direction-cosine matrix, dcm = R^T: row k is the frame&apos;s axis k in fixed-frame components (OpenFAST&apos;s mesh Orientation); entry (1,1). All 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[9].dcm12" valueReference="440" description="Orientation of load station 9, dcm entry (1,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[9].dcm13" valueReference="441" description="Orientation of load station 9, dcm entry (1,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[9].dcm21" valueReference="442" description="Orientation of load station 9, dcm entry (2,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[9].dcm22" valueReference="443" description="Orientation of load station 9, dcm entry (2,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[9].dcm23" valueReference="444" description="Orientation of load station 9, dcm entry (2,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[9].dcm31" valueReference="445" description="Orientation of load station 9, dcm entry (3,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[9].dcm32" valueReference="446" description="Orientation of load station 9, dcm entry (3,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[9].dcm33" valueReference="447" description="Orientation of load station 9, dcm entry (3,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[9].omega1" valueReference="448" description="Angular velocity of load station 9&apos;s blade frame, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[9].omega2" valueReference="449" description="Angular velocity of load station 9, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[9].omega3" valueReference="450" description="Angular velocity of load station 9, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[10].x1" valueReference="451" description="Position of load station 10 on the deformed blade axis, fixed-frame x1 component (the shape functions at the station&apos;s radius applied to the nodal values, the same that distribute its loads); 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[10].x2" valueReference="452" description="Position of load station 10, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[10].x3" valueReference="453" description="Position of load station 10, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[10].v1" valueReference="454" description="Velocity of load station 10, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[10].v2" valueReference="455" description="Velocity of load station 10, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[10].v3" valueReference="456" description="Velocity of load station 10, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[10].dcm11" valueReference="457" description="Orientation of load station 10&apos;s blade frame (the root frame turned by the elastic rotation there, no pretwist) as a direction-cosine matrix, dcm = R^T: row k is the frame&apos;s axis k in fixed-frame components (OpenFAST&apos;s mesh Orientation); entry (1,1). All 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[10].dcm12" valueReference="458" description="Orientation of load station 10, dcm entry (1,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[10].dcm13" valueReference="459" description="Orientation of load station 10, dcm entry (1,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[10].dcm21" valueReference="460" description="Orientation of load station 10, dcm entry (2,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[10].dcm22" valueReference="461" description="Orientation of load station 10, dcm entry (2,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[10].dcm23" valueReference="462" description="Orientation of load station 10, dcm entry (2,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[10].dcm31" valueReference="463" description="Orientation of load station 10, dcm entry (3,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[10].dcm32" valueReference="464" description="Orientation of load station 10, dcm entry (3,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[10].dcm33" valueReference="465" description="Orientation of load station 10, dcm entry (3,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[10].omega1" valueReference="466" description="Angular velocity of load station 10&apos;s blade frame, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[10].omega2" valueReference="467" description="Angular velocity of load station 10, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[10].omega3" valueReference="468" description="Angular velocity of load station 10, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[11].x1" valueReference="469" description="Position of load station 11 on the deformed blade axis, fixed-frame x1 component (the shape functions at the station&apos;s radius applied to the nodal values, the same that distribute its loads); 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[11].x2" valueReference="470" description="Position of load station 11, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[11].x3" valueReference="471" description="Position of load station 11, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[11].v1" valueReference="472" description="Velocity of load station 11, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[11].v2" valueReference="473" description="Velocity of load station 11, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[11].v3" valueReference="474" description="Velocity of load station 11, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[11].dcm11" valueReference="475" description="Orientation of load station 11&apos;s blade frame (the root frame turned by the elastic rotation there, no pretwist) as a direction-cosine matrix, dcm = R^T: row k is the frame&apos;s axis k in fixed-frame components (OpenFAST&apos;s mesh Orientation); entry (1,1). All 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[11].dcm12" valueReference="476" description="Orientation of load station 11, dcm entry (1,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[11].dcm13" valueReference="477" description="Orientation of load station 11, dcm entry (1,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[11].dcm21" valueReference="478" description="Orientation of load station 11, dcm entry (2,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[11].dcm22" valueReference="479" description="Orientation of load station 11, dcm entry (2,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[11].dcm23" valueReference="480" description="Orientation of load station 11, dcm entry (2,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[11].dcm31" valueReference="481" description="Orientation of load station 11, dcm entry (3,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[11].dcm32" valueReference="482" description="Orientation of load station 11, dcm entry (3,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[11].dcm33" valueReference="483" description="Orientation of load station 11, dcm entry (3,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[11].omega1" valueReference="484" description="Angular velocity of load station 11&apos;s blade frame, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[11].omega2" valueReference="485" description="Angular velocity of load station 11, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[11].omega3" valueReference="486" description="Angular velocity of load station 11, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[12].x1" valueReference="487" description="Position of load station 12 on the deformed blade axis, fixed-frame x1 component (the shape functions at the station&apos;s radius applied to the nodal values, the same that distribute its loads); 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[12].x2" valueReference="488" description="Position of load station 12, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[12].x3" valueReference="489" description="Position of load station 12, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[12].v1" valueReference="490" description="Velocity of load station 12, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[12].v2" valueReference="491" description="Velocity of load station 12, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[12].v3" valueReference="492" description="Velocity of load station 12, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[12].dcm11" valueReference="493" description="Orientation of load station 12&apos;s blade frame (the root frame turned by the elastic rotation there, no pretwist) as a direction-cosine matrix, dcm = R^T: row k is the frame&apos;s axis k in fixed-frame components (OpenFAST&apos;s mesh Orientation); entry (1,1). All 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[12].dcm12" valueReference="494" description="Orientation of load station 12, dcm entry (1,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[12].dcm13" valueReference="495" description="Orientation of load station 12, dcm entry (1,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[12].dcm21" valueReference="496" description="Orientation of load station 12, dcm entry (2,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[12].dcm22" valueReference="497" description="Orientation of load station 12, dcm entry (2,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[12].dcm23" valueReference="498" description="Orientation of load station 12, dcm entry (2,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[12].dcm31" valueReference="499" description="Orientation of load station 12, dcm entry (3,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[12].dcm32" valueReference="500" description="Orientation of load station 12, dcm entry (3,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[12].dcm33" valueReference="501" description="Orientation of load station 12, dcm entry (3,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[12].omega1" valueReference="502" description="Angular velocity of load station 12&apos;s blade frame, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[12].omega2" valueReference="503" description="Angular velocity of load station 12, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[12].omega3" valueReference="504" description="Angular velocity of load station 12, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[13].x1" valueReference="505" description="Position of load station 13 on the deformed blade axis, fixed-frame x1 component (the shape functions at the station&apos;s radius applied to the nodal values, the same that distribute its loads); 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[13].x2" valueReference="506" description="Position of load station 13, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[13].x3" valueReference="507" description="Position of load station 13, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[13].v1" valueReference="508" description="Velocity of load station 13, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[13].v2" valueReference="509" description="Velocity of load station 13, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[13].v3" valueReference="510" description="Velocity of load station 13, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[13].dcm11" valueReference="511" description="Orientation of load station 13&apos;s blade frame (the root frame turned by the elastic rotation there, no pretwist) as a direction-cosine matrix, dcm = R^T: row k is the frame&apos;s axis k in fixed-frame components (OpenFAST&apos;s mesh Orientation); entry (1,1). All 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[13].dcm12" valueReference="512" description="Orientation of load station 13, dcm entry (1,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[13].dcm13" valueReference="513" description="Orientation of load station 13, dcm entry (1,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[13].dcm21" valueReference="514" description="Orientation of load station 13, dcm entry (2,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[13].dcm22" valueReference="515" description="Orientation of load station 13, dcm entry (2,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[13].dcm23" valueReference="516" description="Orientation of load station 13, dcm entry (2,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[13].dcm31" valueReference="517" description="Orientation of load station 13, dcm entry (3,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[13].dcm32" valueReference="518" description="Orientation of load station 13, dcm entry (3,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[13].dcm33" valueReference="519" description="Orientation of load station 13, dcm entry (3,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[13].omega1" valueReference="520" description="Angular velocity of load station 13&apos;s blade frame, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[13].omega2" valueReference="521" description="Angular velocity of load station 13, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[13].omega3" valueReference="522" description="Angular velocity of load station 13, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[14].x1" valueReference="523" description="Position of load station 14 on the deformed blade axis, fixed-frame x1 component (the shape functions at the station&apos;s radius applied to the nodal values, the same that distribute its loads); 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[14].x2" valueReference="524" description="Position of load station 14, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[14].x3" valueReference="525" description="Position of load station 14, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[14].v1" valueReference="526" description="Velocity of load station 14, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[14].v2" valueReference="527" description="Velocity of load station 14, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[14].v3" valueReference="528" description="Velocity of load station 14, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[14].dcm11" valueReference="529" description="Orientation of load station 14&apos;s blade frame (the root frame turned by the elastic rotation there, no pretwist) as a direction-cosine matrix, dcm = R^T: row k is the frame&apos;s axis k in fixed-frame components (OpenFAST&apos;s mesh Orientation); entry (1,1). All 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[14].dcm12" valueReference="530" description="Orientation of load station 14, dcm entry (1,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[14].dcm13" valueReference="531" description="Orientation of load station 14, dcm entry (1,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[14].dcm21" valueReference="532" description="Orientation of load station 14, dcm entry (2,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[14].dcm22" valueReference="533" description="Orientation of load station 14, dcm entry (2,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[14].dcm23" valueReference="534" description="Orientation of load station 14, dcm entry (2,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[14].dcm31" valueReference="535" description="Orientation of load station 14, dcm entry (3,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[14].dcm32" valueReference="536" description="Orientation of load station 14, dcm entry (3,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[14].dcm33" valueReference="537" description="Orientation of load station 14, dcm entry (3,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[14].omega1" valueReference="538" description="Angular velocity of load station 14&apos;s blade frame, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[14].omega2" valueReference="539" description="Angular velocity of load station 14, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[14].omega3" valueReference="540" description="Angular velocity of load station 14, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[15].x1" valueReference="541" description="Position of load station 15 on the deformed blade axis, fixed-frame x1 component (the shape functions at the station&apos;s radius applied to the nodal values, the same that distribute its loads); 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[15].x2" valueReference="542" description="Position of load station 15, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[15].x3" valueReference="543" description="Position of load station 15, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[15].v1" valueReference="544" description="Velocity of load station 15, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[15].v2" valueReference="545" description="Velocity of load station 15, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[15].v3" valueReference="546" description="Velocity of load station 15, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[15].dcm11" valueReference="547" description="Orientation of load station 15&apos;s blade frame (the root frame turned by the elastic rotation there, no pretwist) as a direction-cosine matrix, dcm = R^T: row k is the frame&apos;s axis k in fixed-frame components (OpenFAST&apos;s mesh Orientation); entry (1,1). All 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[15].dcm12" valueReference="548" description="Orientation of load station 15, dcm entry (1,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[15].dcm13" valueReference="549" description="Orientation of load station 15, dcm entry (1,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[15].dcm21" valueReference="550" description="Orientation of load station 15, dcm entry (2,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[15].dcm22" valueReference="551" description="Orientation of load station 15, dcm entry (2,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[15].dcm23" valueReference="552" description="Orientation of load station 15, dcm entry (2,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[15].dcm31" valueReference="553" description="Orientation of load station 15, dcm entry (3,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[15].dcm32" valueReference="554" description="Orientation of load station 15, dcm entry (3,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[15].dcm33" valueReference="555" description="Orientation of load station 15, dcm entry (3,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[15].omega1" valueReference="556" description="Angular velocity of load station 15&apos;s blade frame, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[15].omega2" valueReference="557" description="Angular velocity of load station 15, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[15].omega3" valueReference="558" description="Angular velocity of load station 15, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[16].x1" valueReference="559" description="Position of load station 16 on the deformed blade axis, fixed-frame x1 component (the shape functions at the station&apos;s radius applied to the nodal values, the same that distribute its loads); 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[16].x2" valueReference="560" description="Position of load station 16, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[16].x3" valueReference="561" description="Position of load station 16, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[16].v1" valueReference="562" description="Velocity of load station 16, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[16].v2" valueReference="563" description="Velocity of load station 16, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[16].v3" valueReference="564" description="Velocity of load station 16, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[16].dcm11" valueReference="565" description="Orientation of load station 16&apos;s blade frame (the root frame turned by the elastic rotation there, no pretwist) as a direction-cosine matrix, dcm = R^T: row k is the frame&apos;s axis k in fixed-frame components (OpenFAST&apos;s mesh Orientation); entry (1,1). All 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[16].dcm12" valueReference="566" description="Orientation of load station 16, dcm entry (1,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[16].dcm13" valueReference="567" description="Orientation of load station 16, dcm entry (1,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[16].dcm21" valueReference="568" description="Orientation of load station 16, dcm entry (2,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[16].dcm22" valueReference="569" description="Orientation of load station 16, dcm entry (2,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[16].dcm23" valueReference="570" description="Orientation of load station 16, dcm entry (2,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[16].dcm31" valueReference="571" description="Orientation of load station 16, dcm entry (3,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[16].dcm32" valueReference="572" description="Orientation of load station 16, dcm entry (3,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[16].dcm33" valueReference="573" description="Orientation of load station 16, dcm entry (3,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[16].omega1" valueReference="574" description="Angular velocity of load station 16&apos;s blade frame, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[16].omega2" valueReference="575" description="Angular velocity of load station 16, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[16].omega3" valueReference="576" description="Angular velocity of load station 16, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[17].x1" valueReference="577" description="Position of load station 17 on the deformed blade axis, fixed-frame x1 component (the shape functions at the station&apos;s radius applied to the nodal values, the same that distribute its loads); 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[17].x2" valueReference="578" description="Position of load station 17, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[17].x3" valueReference="579" description="Position of load station 17, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[17].v1" valueReference="580" description="Velocity of load station 17, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[17].v2" valueReference="581" description="Velocity of load station 17, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[17].v3" valueReference="582" description="Velocity of load station 17, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[17].dcm11" valueReference="583" description="Orientation of load station 17&apos;s blade frame (the root frame turned by the elastic rotation there, no pretwist) as a direction-cosine matrix, dcm = R^T: row k is the frame&apos;s axis k in fixed-frame components (OpenFAST&apos;s mesh Orientation); entry (1,1). All 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[17].dcm12" valueReference="584" description="Orientation of load station 17, dcm entry (1,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[17].dcm13" valueReference="585" description="Orientation of load station 17, dcm entry (1,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[17].dcm21" valueReference="586" description="Orientation of load station 17, dcm entry (2,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[17].dcm22" valueReference="587" description="Orientation of load station 17, dcm entry (2,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[17].dcm23" valueReference="588" description="Orientation of load station 17, dcm entry (2,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[17].dcm31" valueReference="589" description="Orientation of load station 17, dcm entry (3,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[17].dcm32" valueReference="590" description="Orientation of load station 17, dcm entry (3,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[17].dcm33" valueReference="591" description="Orientation of load station 17, dcm entry (3,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[17].omega1" valueReference="592" description="Angular velocity of load station 17&apos;s blade frame, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[17].omega2" valueReference="593" description="Angular velocity of load station 17, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[17].omega3" valueReference="594" description="Angular velocity of load station 17, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[18].x1" valueReference="595" description="Position of load station 18 on the deformed blade axis, fixed-frame x1 component (the shape functions at the station&apos;s radius applied to the nodal values, the same that distribute its loads); 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[18].x2" valueReference="596" description="Position of load station 18, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[18].x3" valueReference="597" description="Position of load station 18, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[18].v1" valueReference="598" description="Velocity of load station 18, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[18].v2" valueReference="599" description="Velocity of load station 18, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[18].v3" valueReference="600" description="Velocity of load station 18, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[18].dcm11" valueReference="601" description="Orientation of load station 18&apos;s blade frame (the root frame turned by the elastic rotation there, no pretwist) as a direction-cosine matrix, dcm = R^T: row k is the frame&apos;s axis k in fixed-frame components (OpenFAST&apos;s mesh Orientation); entry (1,1). All 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[18].dcm12" valueReference="602" description="Orientation of load station 18, dcm entry (1,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[18].dcm13" valueReference="603" description="Orientation of load station 18, dcm entry (1,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[18].dcm21" valueReference="604" description="Orientation of load station 18, dcm entry (2,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[18].dcm22" valueReference="605" description="Orientation of load station 18, dcm entry (2,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[18].dcm23" valueReference="606" description="Orientation of load station 18, dcm entry (2,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[18].dcm31" valueReference="607" description="Orientation of load station 18, dcm entry (3,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[18].dcm32" valueReference="608" description="Orientation of load station 18, dcm entry (3,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[18].dcm33" valueReference="609" description="Orientation of load station 18, dcm entry (3,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[18].omega1" valueReference="610" description="Angular velocity of load station 18&apos;s blade frame, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[18].omega2" valueReference="611" description="Angular velocity of load station 18, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[18].omega3" valueReference="612" description="Angular velocity of load station 18, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[19].x1" valueReference="613" description="Position of load station 19 on the deformed blade axis, fixed-frame x1 component (the shape functions at the station&apos;s radius applied to the nodal values, the same that distribute its loads); 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[19].x2" valueReference="614" description="Position of load station 19, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[19].x3" valueReference="615" description="Position of load station 19, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[19].v1" valueReference="616" description="Velocity of load station 19, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[19].v2" valueReference="617" description="Velocity of load station 19, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[19].v3" valueReference="618" description="Velocity of load station 19, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[19].dcm11" valueReference="619" description="Orientation of load station 19&apos;s blade frame (the root frame turned by the elastic rotation there, no pretwist) as a direction-cosine matrix, dcm = R^T: row k is the frame&apos;s axis k in fixed-frame components (OpenFAST&apos;s mesh Orientation); entry (1,1). All 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[19].dcm12" valueReference="620" description="Orientation of load station 19, dcm entry (1,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[19].dcm13" valueReference="621" description="Orientation of load station 19, dcm entry (1,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[19].dcm21" valueReference="622" description="Orientation of load station 19, dcm entry (2,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[19].dcm22" valueReference="623" description="Orientation of load station 19, dcm entry (2,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[19].dcm23" valueReference="624" description="Orientation of load station 19, dcm entry (2,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[19].dcm31" valueReference="625" description="Orientation of load station 19, dcm entry (3,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[19].dcm32" valueReference="626" description="Orientation of load station 19, dcm entry (3,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[19].dcm33" valueReference="627" description="Orientation of load station 19, dcm entry (3,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[19].omega1" valueReference="628" description="Angular velocity of load station 19&apos;s blade frame, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[19].omega2" valueReference="629" description="Angular velocity of load station 19, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[19].omega3" valueReference="630" description="Angular velocity of load station 19, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[20].x1" valueReference="631" description="Position of load station 20 on the deformed blade axis, fixed-frame x1 component (the shape functions at the station&apos;s radius applied to the nodal values, the same that distribute its loads); 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[20].x2" valueReference="632" description="Position of load station 20, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[20].x3" valueReference="633" description="Position of load station 20, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[20].v1" valueReference="634" description="Velocity of load station 20, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[20].v2" valueReference="635" description="Velocity of load station 20, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[20].v3" valueReference="636" description="Velocity of load station 20, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[20].dcm11" valueReference="637" description="Orientation of load station 20&apos;s blade frame (the root frame turned by the elastic rotation there, no pretwist) as a direction-cosine matrix, dcm = R^T: row k is the frame&apos;s axis k in fixed-frame components (OpenFAST&apos;s mesh Orientation); entry (1,1). All 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[20].dcm12" valueReference="638" description="Orientation of load station 20, dcm entry (1,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[20].dcm13" valueReference="639" description="Orientation of load station 20, dcm entry (1,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[20].dcm21" valueReference="640" description="Orientation of load station 20, dcm entry (2,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[20].dcm22" valueReference="641" description="Orientation of load station 20, dcm entry (2,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[20].dcm23" valueReference="642" description="Orientation of load station 20, dcm entry (2,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[20].dcm31" valueReference="643" description="Orientation of load station 20, dcm entry (3,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[20].dcm32" valueReference="644" description="Orientation of load station 20, dcm entry (3,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[20].dcm33" valueReference="645" description="Orientation of load station 20, dcm entry (3,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[20].omega1" valueReference="646" description="Angular velocity of load station 20&apos;s blade frame, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[20].omega2" valueReference="647" description="Angular velocity of load station 20, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[20].omega3" valueReference="648" description="Angular velocity of load station 20, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[21].x1" valueReference="649" description="Position of load station 21 on the deformed blade axis, fixed-frame x1 component (the shape functions at the station&apos;s radius applied to the nodal values, the same that distribute its loads); 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[21].x2" valueReference="650" description="Position of load station 21, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[21].x3" valueReference="651" description="Position of load station 21, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[21].v1" valueReference="652" description="Velocity of load station 21, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[21].v2" valueReference="653" description="Velocity of load station 21, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[21].v3" valueReference="654" description="Velocity of load station 21, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[21].dcm11" valueReference="655" description="Orientation of load station 21&apos;s blade frame (the root frame turned by the elastic rotation there, no pretwist) as a direction-cosine matrix, dcm = R^T: row k is the frame&apos;s axis k in fixed-frame components (OpenFAST&apos;s mesh Orientation); entry (1,1). All 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[21].dcm12" valueReference="656" description="Orientation of load station 21, dcm entry (1,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[21].dcm13" valueReference="657" description="Orientation of load station 21, dcm entry (1,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[21].dcm21" valueReference="658" description="Orientation of load station 21, dcm entry (2,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[21].dcm22" valueReference="659" description="Orientation of load station 21, dcm entry (2,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[21].dcm23" valueReference="660" description="Orientation of load station 21, dcm entry (2,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[21].dcm31" valueReference="661" description="Orientation of load station 21, dcm entry (3,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[21].dcm32" valueReference="662" description="Orientation of load station 21, dcm entry (3,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[21].dcm33" valueReference="663" description="Orientation of load station 21, dcm entry (3,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[21].omega1" valueReference="664" description="Angular velocity of load station 21&apos;s blade frame, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[21].omega2" valueReference="665" description="Angular velocity of load station 21, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[21].omega3" valueReference="666" description="Angular velocity of load station 21, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[22].x1" valueReference="667" description="Position of load station 22 on the deformed blade axis, fixed-frame x1 component (the shape functions at the station&apos;s radius applied to the nodal values, the same that distribute its loads); 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[22].x2" valueReference="668" description="Position of load station 22, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[22].x3" valueReference="669" description="Position of load station 22, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[22].v1" valueReference="670" description="Velocity of load station 22, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[22].v2" valueReference="671" description="Velocity of load station 22, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[22].v3" valueReference="672" description="Velocity of load station 22, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[22].dcm11" valueReference="673" description="Orientation of load station 22&apos;s blade frame (the root frame turned by the elastic rotation there, no pretwist) as a direction-cosine matrix, dcm = R^T: row k is the frame&apos;s axis k in fixed-frame components (OpenFAST&apos;s mesh Orientation); entry (1,1). All 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[22].dcm12" valueReference="674" description="Orientation of load station 22, dcm entry (1,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[22].dcm13" valueReference="675" description="Orientation of load station 22, dcm entry (1,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[22].dcm21" valueReference="676" description="Orientation of load station 22, dcm entry (2,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[22].dcm22" valueReference="677" description="Orientation of load station 22, dcm entry (2,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[22].dcm23" valueReference="678" description="Orientation of load station 22, dcm entry (2,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[22].dcm31" valueReference="679" description="Orientation of load station 22, dcm entry (3,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[22].dcm32" valueReference="680" description="Orientation of load station 22, dcm entry (3,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[22].dcm33" valueReference="681" description="Orientation of load station 22, dcm entry (3,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[22].omega1" valueReference="682" description="Angular velocity of load station 22&apos;s blade frame, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[22].omega2" valueReference="683" description="Angular velocity of load station 22, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[22].omega3" valueReference="684" description="Angular velocity of load station 22, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[23].x1" valueReference="685" description="Position of load station 23 on the deformed blade axis, fixed-frame x1 component (the shape functions at the station&apos;s radius applied to the nodal values, the same that distribute its loads); 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[23].x2" valueReference="686" description="Position of load station 23, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[23].x3" valueReference="687" description="Position of load station 23, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[23].v1" valueReference="688" description="Velocity of load station 23, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[23].v2" valueReference="689" description="Velocity of load station 23, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[23].v3" valueReference="690" description="Velocity of load station 23, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[23].dcm11" valueReference="691" description="Orientation of load station 23&apos;s blade frame (the root frame turned by the elastic rotation there, no pretwist) as a direction-cosine matrix, dcm = R^T: row k is the frame&apos;s axis k in fixed-frame components (OpenFAST&apos;s mesh Orientation); entry (1,1). All 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[23].dcm12" valueReference="692" description="Orientation of load station 23, dcm entry (1,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[23].dcm13" valueReference="693" description="Orientation of load station 23, dcm entry (1,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[23].dcm21" valueReference="694" description="Orientation of load station 23, dcm entry (2,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[23].dcm22" valueReference="695" description="Orientation of load station 23, dcm entry (2,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[23].dcm23" valueReference="696" description="Orientation of load station 23, dcm entry (2,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[23].dcm31" valueReference="697" description="Orientation of load station 23, dcm entry (3,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[23].dcm32" valueReference="698" description="Orientation of load station 23, dcm entry (3,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[23].dcm33" valueReference="699" description="Orientation of load station 23, dcm entry (3,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[23].omega1" valueReference="700" description="Angular velocity of load station 23&apos;s blade frame, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[23].omega2" valueReference="701" description="Angular velocity of load station 23, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[23].omega3" valueReference="702" description="Angular velocity of load station 23, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[24].x1" valueReference="703" description="Position of load station 24 on the deformed blade axis, fixed-frame x1 component (the shape functions at the station&apos;s radius applied to the nodal values, the same that distribute its loads); 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[24].x2" valueReference="704" description="Position of load station 24, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[24].x3" valueReference="705" description="Position of load station 24, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[24].v1" valueReference="706" description="Velocity of load station 24, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[24].v2" valueReference="707" description="Velocity of load station 24, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[24].v3" valueReference="708" description="Velocity of load station 24, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[24].dcm11" valueReference="709" description="Orientation of load station 24&apos;s blade frame (the root frame turned by the elastic rotation there, no pretwist) as a direction-cosine matrix, dcm = R^T: row k is the frame&apos;s axis k in fixed-frame components (OpenFAST&apos;s mesh Orientation); entry (1,1). All 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[24].dcm12" valueReference="710" description="Orientation of load station 24, dcm entry (1,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[24].dcm13" valueReference="711" description="Orientation of load station 24, dcm entry (1,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[24].dcm21" valueReference="712" description="Orientation of load station 24, dcm entry (2,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[24].dcm22" valueReference="713" description="Orientation of load station 24, dcm entry (2,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[24].dcm23" valueReference="714" description="Orientation of load station 24, dcm entry (2,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[24].dcm31" valueReference="715" description="Orientation of load station 24, dcm entry (3,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[24].dcm32" valueReference="716" description="Orientation of load station 24, dcm entry (3,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[24].dcm33" valueReference="717" description="Orientation of load station 24, dcm entry (3,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[24].omega1" valueReference="718" description="Angular velocity of load station 24&apos;s blade frame, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[24].omega2" valueReference="719" description="Angular velocity of load station 24, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[24].omega3" valueReference="720" description="Angular velocity of load station 24, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[25].x1" valueReference="721" description="Position of load station 25 on the deformed blade axis, fixed-frame x1 component (the shape functions at the station&apos;s radius applied to the nodal values, the same that distribute its loads); 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[25].x2" valueReference="722" description="Position of load station 25, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[25].x3" valueReference="723" description="Position of load station 25, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[25].v1" valueReference="724" description="Velocity of load station 25, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[25].v2" valueReference="725" description="Velocity of load station 25, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[25].v3" valueReference="726" description="Velocity of load station 25, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[25].dcm11" valueReference="727" description="Orientation of load station 25&apos;s blade frame (the root frame turned by the elastic rotation there, no pretwist) as a direction-cosine matrix, dcm = R^T: row k is the frame&apos;s axis k in fixed-frame components (OpenFAST&apos;s mesh Orientation); entry (1,1). All 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[25].dcm12" valueReference="728" description="Orientation of load station 25, dcm entry (1,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[25].dcm13" valueReference="729" description="Orientation of load station 25, dcm entry (1,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[25].dcm21" valueReference="730" description="Orientation of load station 25, dcm entry (2,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[25].dcm22" valueReference="731" description="Orientation of load station 25, dcm entry (2,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[25].dcm23" valueReference="732" description="Orientation of load station 25, dcm entry (2,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[25].dcm31" valueReference="733" description="Orientation of load station 25, dcm entry (3,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[25].dcm32" valueReference="734" description="Orientation of load station 25, dcm entry (3,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[25].dcm33" valueReference="735" description="Orientation of load station 25, dcm entry (3,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[25].omega1" valueReference="736" description="Angular velocity of load station 25&apos;s blade frame, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[25].omega2" valueReference="737" description="Angular velocity of load station 25, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[25].omega3" valueReference="738" description="Angular velocity of load station 25, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[26].x1" valueReference="739" description="Position of load station 26 on the deformed blade axis, fixed-frame x1 component (the shape functions at the station&apos;s radius applied to the nodal values, the same that distribute its loads); 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[26].x2" valueReference="740" description="Position of load station 26, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[26].x3" valueReference="741" description="Position of load station 26, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[26].v1" valueReference="742" description="Velocity of load station 26, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[26].v2" valueReference="743" description="Velocity of load station 26, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[26].v3" valueReference="744" description="Velocity of load station 26, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[26].dcm11" valueReference="745" description="Orientation of load station 26&apos;s blade frame (the root frame turned by the elastic rotation there, no pretwist) as a direction-cosine matrix, dcm = R^T: row k is the frame&apos;s axis k in fixed-frame components (OpenFAST&apos;s mesh Orientation); entry (1,1). All 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[26].dcm12" valueReference="746" description="Orientation of load station 26, dcm entry (1,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[26].dcm13" valueReference="747" description="Orientation of load station 26, dcm entry (1,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[26].dcm21" valueReference="748" description="Orientation of load station 26, dcm entry (2,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[26].dcm22" valueReference="749" description="Orientation of load station 26, dcm entry (2,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[26].dcm23" valueReference="750" description="Orientation of load station 26, dcm entry (2,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[26].dcm31" valueReference="751" description="Orientation of load station 26, dcm entry (3,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[26].dcm32" valueReference="752" description="Orientation of load station 26, dcm entry (3,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[26].dcm33" valueReference="753" description="Orientation of load station 26, dcm entry (3,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[26].omega1" valueReference="754" description="Angular velocity of load station 26&apos;s blade frame, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[26].omega2" valueReference="755" description="Angular velocity of load station 26, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[26].omega3" valueReference="756" description="Angular velocity of load station 26, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[27].x1" valueReference="757" description="Position of load station 27 on the deformed blade axis, fixed-frame x1 component (the shape functions at the station&apos;s radius applied to the nodal values, the same that distribute its loads); 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[27].x2" valueReference="758" description="Position of load station 27, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[27].x3" valueReference="759" description="Position of load station 27, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[27].v1" valueReference="760" description="Velocity of load station 27, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[27].v2" valueReference="761" description="Velocity of load station 27, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[27].v3" valueReference="762" description="Velocity of load station 27, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[27].dcm11" valueReference="763" description="Orientation of load station 27&apos;s blade frame (the root frame turned by the elastic rotation there, no pretwist) as a direction-cosine matrix, dcm = R^T: row k is the frame&apos;s axis k in fixed-frame components (OpenFAST&apos;s mesh Orientation); entry (1,1). All 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[27].dcm12" valueReference="764" description="Orientation of load station 27, dcm entry (1,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[27].dcm13" valueReference="765" description="Orientation of load station 27, dcm entry (1,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[27].dcm21" valueReference="766" description="Orientation of load station 27, dcm entry (2,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[27].dcm22" valueReference="767" description="Orientation of load station 27, dcm entry (2,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[27].dcm23" valueReference="768" description="Orientation of load station 27, dcm entry (2,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[27].dcm31" valueReference="769" description="Orientation of load station 27, dcm entry (3,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[27].dcm32" valueReference="770" description="Orientation of load station 27, dcm entry (3,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[27].dcm33" valueReference="771" description="Orientation of load station 27, dcm entry (3,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[27].omega1" valueReference="772" description="Angular velocity of load station 27&apos;s blade frame, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[27].omega2" valueReference="773" description="Angular velocity of load station 27, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[27].omega3" valueReference="774" description="Angular velocity of load station 27, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[28].x1" valueReference="775" description="Position of load station 28 on the deformed blade axis, fixed-frame x1 component (the shape functions at the station&apos;s radius applied to the nodal values, the same that distribute its loads); 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[28].x2" valueReference="776" description="Position of load station 28, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[28].x3" valueReference="777" description="Position of load station 28, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[28].v1" valueReference="778" description="Velocity of load station 28, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[28].v2" valueReference="779" description="Velocity of load station 28, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[28].v3" valueReference="780" description="Velocity of load station 28, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[28].dcm11" valueReference="781" description="Orientation of load station 28&apos;s blade frame (the root frame turned by the elastic rotation there, no pretwist) as a direction-cosine matrix, dcm = R^T: row k is the frame&apos;s axis k in fixed-frame components (OpenFAST&apos;s mesh Orientation); entry (1,1). All 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[28].dcm12" valueReference="782" description="Orientation of load station 28, dcm entry (1,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[28].dcm13" valueReference="783" description="Orientation of load station 28, dcm entry (1,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[28].dcm21" valueReference="784" description="Orientation of load station 28, dcm entry (2,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[28].dcm22" valueReference="785" description="Orientation of load station 28, dcm entry (2,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[28].dcm23" valueReference="786" description="Orientation of load station 28, dcm entry (2,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[28].dcm31" valueReference="787" description="Orientation of load station 28, dcm entry (3,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[28].dcm32" valueReference="788" description="Orientation of load station 28, dcm entry (3,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[28].dcm33" valueReference="789" description="Orientation of load station 28, dcm entry (3,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[28].omega1" valueReference="790" description="Angular velocity of load station 28&apos;s blade frame, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[28].omega2" valueReference="791" description="Angular velocity of load station 28, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[28].omega3" valueReference="792" description="Angular velocity of load station 28, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[29].x1" valueReference="793" description="Position of load station 29 on the deformed blade axis, fixed-frame x1 component (the shape functions at the station&apos;s radius applied to the nodal values, the same that distribute its loads); 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[29].x2" valueReference="794" description="Position of load station 29, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[29].x3" valueReference="795" description="Position of load station 29, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[29].v1" valueReference="796" description="Velocity of load station 29, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[29].v2" valueReference="797" description="Velocity of load station 29, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[29].v3" valueReference="798" description="Velocity of load station 29, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[29].dcm11" valueReference="799" description="Orientation of load station 29&apos;s blade frame (the root frame turned by the elastic rotation there, no pretwist) as a direction-cosine matrix, dcm = R^T: row k is the frame&apos;s axis k in fixed-frame components (OpenFAST&apos;s mesh Orientation); entry (1,1). All 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[29].dcm12" valueReference="800" description="Orientation of load station 29, dcm entry (1,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[29].dcm13" valueReference="801" description="Orientation of load station 29, dcm entry (1,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[29].dcm21" valueReference="802" description="Orientation of load station 29, dcm entry (2,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[29].dcm22" valueReference="803" description="Orientation of load station 29, dcm entry (2,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[29].dcm23" valueReference="804" description="Orientation of load station 29, dcm entry (2,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[29].dcm31" valueReference="805" description="Orientation of load station 29, dcm entry (3,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[29].dcm32" valueReference="806" description="Orientation of load station 29, dcm entry (3,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[29].dcm33" valueReference="807" description="Orientation of load station 29, dcm entry (3,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[29].omega1" valueReference="808" description="Angular velocity of load station 29&apos;s blade frame, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[29].omega2" valueReference="809" description="Angular velocity of load station 29, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[29].omega3" valueReference="810" description="Angular velocity of load station 29, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[30].x1" valueReference="811" description="Position of load station 30 on the deformed blade axis, fixed-frame x1 component (the shape functions at the station&apos;s radius applied to the nodal values, the same that distribute its loads); 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[30].x2" valueReference="812" description="Position of load station 30, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[30].x3" valueReference="813" description="Position of load station 30, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[30].v1" valueReference="814" description="Velocity of load station 30, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[30].v2" valueReference="815" description="Velocity of load station 30, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[30].v3" valueReference="816" description="Velocity of load station 30, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[30].dcm11" valueReference="817" description="Orientation of load station 30&apos;s blade frame (the root frame turned by the elastic rotation there, no pretwist) as a direction-cosine matrix, dcm = R^T: row k is the frame&apos;s axis k in fixed-frame components (OpenFAST&apos;s mesh Orientation); entry (1,1). All 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[30].dcm12" valueReference="818" description="Orientation of load station 30, dcm entry (1,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[30].dcm13" valueReference="819" description="Orientation of load station 30, dcm entry (1,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[30].dcm21" valueReference="820" description="Orientation of load station 30, dcm entry (2,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[30].dcm22" valueReference="821" description="Orientation of load station 30, dcm entry (2,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[30].dcm23" valueReference="822" description="Orientation of load station 30, dcm entry (2,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[30].dcm31" valueReference="823" description="Orientation of load station 30, dcm entry (3,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[30].dcm32" valueReference="824" description="Orientation of load station 30, dcm entry (3,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[30].dcm33" valueReference="825" description="Orientation of load station 30, dcm entry (3,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[30].omega1" valueReference="826" description="Angular velocity of load station 30&apos;s blade frame, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[30].omega2" valueReference="827" description="Angular velocity of load station 30, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[30].omega3" valueReference="828" description="Angular velocity of load station 30, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[31].x1" valueReference="829" description="Position of load station 31 on the deformed blade axis, fixed-frame x1 component (the shape functions at the station&apos;s radius applied to the nodal values, the same that distribute its loads); 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[31].x2" valueReference="830" description="Position of load station 31, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[31].x3" valueReference="831" description="Position of load station 31, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[31].v1" valueReference="832" description="Velocity of load station 31, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[31].v2" valueReference="833" description="Velocity of load station 31, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[31].v3" valueReference="834" description="Velocity of load station 31, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[31].dcm11" valueReference="835" description="Orientation of load station 31&apos;s blade frame (the root frame turned by the elastic rotation there, no pretwist) as a direction-cosine matrix, dcm = R^T: row k is the frame&apos;s axis k in fixed-frame components (OpenFAST&apos;s mesh Orientation); entry (1,1). All 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[31].dcm12" valueReference="836" description="Orientation of load station 31, dcm entry (1,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[31].dcm13" valueReference="837" description="Orientation of load station 31, dcm entry (1,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[31].dcm21" valueReference="838" description="Orientation of load station 31, dcm entry (2,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[31].dcm22" valueReference="839" description="Orientation of load station 31, dcm entry (2,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[31].dcm23" valueReference="840" description="Orientation of load station 31, dcm entry (2,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[31].dcm31" valueReference="841" description="Orientation of load station 31, dcm entry (3,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[31].dcm32" valueReference="842" description="Orientation of load station 31, dcm entry (3,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[31].dcm33" valueReference="843" description="Orientation of load station 31, dcm entry (3,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[31].omega1" valueReference="844" description="Angular velocity of load station 31&apos;s blade frame, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[31].omega2" valueReference="845" description="Angular velocity of load station 31, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[31].omega3" valueReference="846" description="Angular velocity of load station 31, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[32].x1" valueReference="847" description="Position of load station 32 on the deformed blade axis, fixed-frame x1 component (the shape functions at the station&apos;s radius applied to the nodal values, the same that distribute its loads); 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[32].x2" valueReference="848" description="Position of load station 32, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[32].x3" valueReference="849" description="Position of load station 32, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[32].v1" valueReference="850" description="Velocity of load station 32, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[32].v2" valueReference="851" description="Velocity of load station 32, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[32].v3" valueReference="852" description="Velocity of load station 32, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[32].dcm11" valueReference="853" description="Orientation of load station 32&apos;s blade frame (the root frame turned by the elastic rotation there, no pretwist) as a direction-cosine matrix, dcm = R^T: row k is the frame&apos;s axis k in fixed-frame components (OpenFAST&apos;s mesh Orientation); entry (1,1). All 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[32].dcm12" valueReference="854" description="Orientation of load station 32, dcm entry (1,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[32].dcm13" valueReference="855" description="Orientation of load station 32, dcm entry (1,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[32].dcm21" valueReference="856" description="Orientation of load station 32, dcm entry (2,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[32].dcm22" valueReference="857" description="Orientation of load station 32, dcm entry (2,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[32].dcm23" valueReference="858" description="Orientation of load station 32, dcm entry (2,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[32].dcm31" valueReference="859" description="Orientation of load station 32, dcm entry (3,1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[32].dcm32" valueReference="860" description="Orientation of load station 32, dcm entry (3,2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[32].dcm33" valueReference="861" description="Orientation of load station 32, dcm entry (3,3)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[32].omega1" valueReference="862" description="Angular velocity of load station 32&apos;s blade frame, fixed-frame x1 component; 0 for an unused station" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[32].omega2" valueReference="863" description="Angular velocity of load station 32, fixed-frame x2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="station[32].omega3" valueReference="864" description="Angular velocity of load station 32, fixed-frame x3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="steady_start" valueReference="865" description="Start from the blade&apos;s steady state at rotor_speed0 and the initial inputs (deflected by the centrifugal load, gravity as it points at t = 0 and the initial loads, at rest in its frames) instead of undeformed, so that a run started at speed is not jolted by its own centrifugal load (issue 18&apos;s blade at 12 rad/s rang 0.30 m axially and 0.43 m edgewise from an undeformed start). Root joints 2 and 3 only: a hinge has no steady state under a torque" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
