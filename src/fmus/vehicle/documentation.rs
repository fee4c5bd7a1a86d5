//! The vehicle's page of `documentation/index.html`.

/// The vehicle FMU's page.
pub const PAGE: &str = r#"
<h1>VehicleHunting: a coach on two bogies as one unit</h1>
<h2>Model</h2>
<p>The carbody of <code>CarBody</code> (lateral <i>y</i>, yaw <i>&psi;</i> and roll
<i>&phi;</i>) on the secondary suspensions of two bogies of <code>BogieHunting</code>, the
front one's pivot at x = +L, the rear one's at x = &minus;L; each bogie is a frame of
<code>BogieFrame</code> with two wheelsets of <code>WheelsetHunting</code> (eq. 1&ndash;4, with
their dampers and contact options), the leading one at +a, the trailing one at &minus;a of
that bogie. One system of 37 states: each bogie's 15 (each wheelset's <i>y</i>,
<i>y&#775;</i>, <i>&psi;</i>, <i>&psi;&#775;</i> and dissipated energy, and the frame's) and
the carbody's 7.</p>
<p>The connections of a co-simulation of these units are made inside one right-hand side,
with the same equations: each frame's secondary springs and dampers act on the relative
motion of the frame and the carbody's pivot above it,
y<sub>f</sub> &minus; (y &plusmn; L &psi; + h2 &phi;) and &psi;<sub>f</sub> &minus; &psi;,
and the carbody feels the opposite. The secondary suspension has one set of parameters, the
carbody's (<code>carbody.ky2</code>, <code>carbody.cy2</code>, <code>carbody.kx2</code>,
<code>carbody.cx2</code>, <code>carbody.b2</code>, with <code>carbody.kz2</code>,
<code>carbody.cz2</code> in roll), for both bogies; each frame has its mass, yaw inertia and
semi-wheelbase (<code>front.frame.mass</code>, <code>rear.frame.a</code>, ...), each wheelset
its own parameters (<code>front.lead.chi</code>, <code>rear.trail.damper_x.c</code>, ...), with
the same meaning, ranges and defaults as in the single FMUs.</p>
<p>The track under each wheelset is an input (<code>front.lead.track_y</code>,
<code>front.trail.track_y</code>, <code>rear.lead.track_y</code>,
<code>rear.trail.track_y</code> and their rates). On one alignment the front bogie's trailing
wheelset meets it 2a/v after the leading one, and the rear bogie's wheelsets 2L/v after the
front bogie's: the master feeds them so.</p>
<p>Energies: each wheelset's and each frame's <code>E_diss</code> are those of their own FMU,
and <code>carbody.E_diss</code> is the <code>CarBody</code>'s (both secondary suspensions and
the vertical dampers), so the frames' secondary dampers are counted twice among them;
<code>E_diss</code> is the vehicle's total, each damper once.</p>
<p><code>v_crit_linear</code> is the lowest speed at which an eigenvalue of the vehicle
linearised about the centre (30 mechanical states; the dampers with their slope at rest,
linear creep, no flange) crosses into the right half-plane.</p>
<h2>Numerics and interfaces</h2>
<p>The same FMI layer and integrator as <code>WheelsetHunting</code>: Co-Simulation with
input interpolation and output derivatives, Model Exchange (37 states, 24 event indicators:
the kinks of each wheelset's dampers, flange and creep saturation), FMU states with
serialization, directional and adjoint derivatives from the analytical Jacobian.</p>
"#;
