//! The bogie frame's page of `documentation/index.html`.

/// The bogie-frame FMU's page.
pub const PAGE: &str = r#"
<h1>BogieFrame: the frame of a two-axle bogie, for co-simulation with two wheelsets</h1>
<h2>Model</h2>
<p>The frame of a bogie, lateral displacement <i>y</i> and yaw <i>&psi;</i> of its centre,
joined to the carbody by the secondary suspension: one spring and one damper per side in each
direction, at lateral distance &plusmn;b2. The carbody's motion at the pivot above the frame
centre is an input (<code>carbody_y</code>, <code>carbody_yd</code>, <code>carbody_psi</code>,
<code>carbody_psid</code>, the <code>front_pivot_*</code> or <code>rear_pivot_*</code> outputs
of a <code>CarBody</code> FMU); left at 0 the carbody is fixed, and the frame is the same, bit
for bit, as before these inputs existed. Its inputs are the suspension reactions
of its two wheelsets (the <code>frame_force_y</code> and <code>frame_moment_z</code> outputs of
two <code>WheelsetHunting</code> FMUs); its outputs are the frame motion at each wheelset, the
<code>frame_*</code> inputs of those FMUs. The front wheelset sits at x = +a, the rear one at
x = &minus;a.</p>
<p>F<sub>c</sub> = 2 k<sub>y2</sub> (y &minus; y<sub>c</sub>) + 2 c<sub>y2</sub> (y&#775; &minus; y&#775;<sub>c</sub>),
M<sub>c</sub> = 2 b2<sup>2</sup> (k<sub>x2</sub> (&psi; &minus; &psi;<sub>c</sub>) + c<sub>x2</sub> (&psi;&#775; &minus; &psi;&#775;<sub>c</sub>)):
the secondary suspension's force and moment on the carbody at the pivot (outputs
<code>carbody_force_y</code>, <code>carbody_moment_z</code>); the frame feels their opposite.<br>
m<sub>f</sub> y&#776; = F<sub>front</sub> + F<sub>rear</sub> &minus; F<sub>c</sub><br>
I<sub>fz</sub> &psi;&#776; = M<sub>front</sub> + M<sub>rear</sub> + a (F<sub>front</sub> &minus; F<sub>rear</sub>)
&minus; M<sub>c</sub><br>
front: y + a &psi;, y&#775; + a &psi;&#775;; rear: y &minus; a &psi;, y&#775; &minus; a &psi;&#775;.
<code>E_diss</code> integrates the power of the secondary dampers.</p>
<p>The default parameters are assumptions of the order of a passenger bogie's (the paper
has no frame): 2600 kg, 1400 kg&middot;m<sup>2</sup>, a = 1.25 m, 0.15 MN/m per secondary spring in
each direction, 20 kN&middot;s/m per lateral secondary damper, no yaw damper, b2 = 1 m.</p>
<h2>Numerics and interfaces</h2>
<p>The same FMI layer as <code>WheelsetHunting</code>: Dormand&ndash;Prince 5(4) under the
tolerance of <code>fmi2SetupExperiment</code>, Co-Simulation with input interpolation and
output derivatives, Model Exchange (five states, no event indicators), FMU states with
serialization, directional derivatives from the analytical Jacobian.</p>
"#;
