//! The wheelset's page of `documentation/index.html`.

/// The wheelset FMU's page: title, equations, numerics, errata.
pub const PAGE: &str = r#"
<h1>WheelsetHunting: railway wheelset hunting with anti-hunting dampers</h1>
<h2>Model</h2>
<p>A wheelset with elastic joints to the bogie frame: lateral displacement <i>y</i> and yaw
<i>&psi;</i>, at forward speed <i>v</i>, with linear creep forces and one spring and one damper
per side in each direction. Equation numbers are those of the paper <em>The influence of
damping characteristic on the stabilization control of hunting motion of a railway vehicle
wheelset</em>.</p>
<p><b>Creep forces on one wheel (1):</b><br>
T<sub>y</sub> = &chi; Q (y&#775;/v &minus; &psi;), &nbsp;
T<sub>x</sub> = &chi; Q ((&lambda;/r) (y &minus; y<sub>t</sub>) + (e/v) &psi;&#775;)<br>
y<sub>t</sub> is the input <code>track_y</code>, the lateral alignment of the track (0 on the
paper's perfect track). Its rate <code>track_yd</code> does not enter: relative to the rail the
lateral creepage is (y&#775; &minus; y&#775;<sub>t</sub>)/v &minus; (&psi; &minus;
y&#775;<sub>t</sub>/v), in which the rail's lateral velocity and its yaw cancel.</p>
<p><b>Equations of motion (3)</b>, with the springs and dampers acting on the motion relative
to the frame (inputs <code>frame_y</code>, <code>frame_psi</code> and their rates):<br>
m<sub>0</sub> y&#776; + 2 F<sub>y</sub> + 2 T<sub>y</sub> + 2 k<sub>y</sub> (y &minus; y<sub>f</sub>) = 0<br>
I<sub>0z</sub> &psi;&#776; + 2 b F<sub>x</sub> + 2 e T<sub>x</sub> + 2 b<sup>2</sup> k<sub>x</sub> (&psi; &minus; &psi;<sub>f</sub>) = 0<br>
With the frame fixed and <code>chi</code> equal in both directions this is eq. (3) of the paper;
with all damper coefficients zero it is eq. (2).</p>
<p><b>Damper law (4)</b>, stroke <i>x</i> = y &minus; y<sub>f</sub> (lateral) or
b (&psi; &minus; &psi;<sub>f</sub>) (longitudinal):<br>
F(x, x&#775;) = c x&#775; + a |x|<sup>&alpha;</sup> (1 + &epsilon; sgn(x x&#775;)) |x&#775;|<sup>&beta;</sup> sgn(x&#775;)<br>
none: c = a = 0; linear viscous (5): a = 0; power law (6): c = 0, &epsilon; = 0;
displacement-dependent: the default, c = 500, a = 6&middot;10<sup>8</sup>, &alpha; = 1.1,
&beta; = 2, &epsilon; = 1.</p>
<p><b>Dissipated energy:</b> <code>E_diss</code> = &int; 2 (F<sub>y</sub> x&#775;<sub>y</sub> + F<sub>x</sub> x&#775;<sub>x</sub>) dt,
integrated with the motion.</p>
<p><b>Critical speeds:</b> <code>v_crit_linear</code> is the lowest speed at which an eigenvalue
of the state matrix of the linearised system crosses into the right half-plane (dampers enter
by their slope at rest: c, plus a when &alpha; = 0 and &beta; = 1). <code>omega_c</code>,
<code>v_c_formula8</code> and <code>v_c_formula8_approx</code> are eq. (8) as printed, which
assumes I<sub>0z</sub> = m<sub>0</sub> e<sup>2</sup> and no dampers: an approximation.</p>
<h2>Numerics</h2>
<p><code>fmi2DoStep</code> integrates with the Dormand&ndash;Prince 5(4) pair, error control
relative to the tolerance of <code>fmi2SetupExperiment</code> (default 1e-8; absolute
tolerances: tolerance &times; 1 mm, 1 cm/s, 1 mrad, 10 mrad/s, 1 J). Where the damper law stops
being smooth (zero stroke or stroke rate of a nonlinear damper) the step is shortened to end
at that point, located on the dense output. Results do not depend on the communication step
beyond the tolerance.</p>
<h2>Interfaces</h2>
<p>Co-Simulation (with input interpolation by first derivatives and first output
derivatives) and Model Exchange (five states including <code>E_diss</code>, four event
indicators: the stroke and the stroke rate of each damper). Both support FMU states with
serialization (versioned, checksummed, bound to the GUID) and directional derivatives from the
analytical Jacobian. Log categories: <code>logStatusError</code> (on from the start),
<code>logStatusWarning</code>, <code>logCalls</code>, <code>logIntegrator</code>.</p>
<h2>Errata of the paper</h2>
<ul>
<li>Axle load: printed "Q = 75,000 kN"; it is 75 kN (75000 N), the default of <code>Q</code>.</li>
<li>Yaw inertia: printed "I<sub>z0</sub> = 874 Nm<sup>2</sup>": the unit is kg&middot;m<sup>2</sup>, and
the remark I<sub>0z</sub> = m<sub>0</sub> e<sup>2</sup> gives 843.75 kg&middot;m<sup>2</sup>; the default
is the listed 874, and only eq. (8) uses m<sub>0</sub> e<sup>2</sup>.</li>
<li>Power law: eq. (6) sets &alpha; = 0, the parameter list says &alpha; = 1. The equation is
the power law; &alpha; = 1 makes it displacement-dependent. Both are a parameter away.</li>
<li>"For &epsilon; = 0, equation (4) yields damping characteristics dependent on both relative
displacement and velocity": it is a &ne; 0 with &alpha; &gt; 0 that does; the paper's
displacement-dependent law has &epsilon; = 1.</li>
<li>Eq. (7) and eq. (8) are approximations: eq. (8) neglects the dampers and sets
I<sub>0z</sub> = m<sub>0</sub> e<sup>2</sup>; <code>v_crit_linear</code> is exact for the linear model.</li>
</ul>
"#;
