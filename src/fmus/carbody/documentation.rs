//! The carbody's page of `documentation/index.html`.

/// The carbody FMU's page.
pub const PAGE: &str = r#"
<h1>CarBody: the carbody of a coach on two bogies, for co-simulation with two BogieFrame FMUs</h1>
<h2>Model</h2>
<p>The carbody, lateral displacement <i>y</i>, yaw <i>&psi;</i> and roll <i>&phi;</i> of its
centre of gravity (with their rates), on the secondary suspensions of two bogies whose pivots
sit at x = +L (front) and x = &minus;L (rear), a height h2 below the centre of gravity. The
carbody's motion at a pivot, on the level of the secondary springs, is
y<sub>p</sub> = y &plusmn; L &psi; + h2 &phi; (and &psi;): the outputs
<code>front_pivot_*</code> and <code>rear_pivot_*</code>. Each secondary suspension is the
<code>BogieFrame</code>'s: per side a lateral and a longitudinal spring and damper at
&plusmn;b2, acting on the relative motion of frame and pivot,</p>
<p>F = 2 k<sub>y2</sub> (y<sub>f</sub> &minus; y<sub>p</sub>) + 2 c<sub>y2</sub> (y&#775;<sub>f</sub> &minus; y&#775;<sub>p</sub>),
M = 2 b2<sup>2</sup> (k<sub>x2</sub> (&psi;<sub>f</sub> &minus; &psi;) + c<sub>x2</sub> (&psi;&#775;<sub>f</sub> &minus; &psi;&#775;)),</p>
<p>plus a vertical spring k<sub>z2</sub> and damper c<sub>z2</sub> per side at &plusmn;b2 (roll
stiffness 2 b2<sup>2</sup> k<sub>z2</sub> per bogie; the frames do not roll):</p>
<p>m y&#776; = F<sub>front</sub> + F<sub>rear</sub><br>
I<sub>z</sub> &psi;&#776; = M<sub>front</sub> + M<sub>rear</sub> + L (F<sub>front</sub> &minus; F<sub>rear</sub>)<br>
I<sub>x</sub> &phi;&#776; = h2 (F<sub>front</sub> + F<sub>rear</sub>) &minus; 4 b2<sup>2</sup> (k<sub>z2</sub> &phi; + c<sub>z2</sub> &phi;&#775;) + m g h2 &phi;</p>
<p>The lateral force at the spring level acts on roll with the lever h2, so sway and roll
couple into the lower sway mode (roll about a centre below the body) and the upper one (about
a centre above it); the last term is gravity, destabilising (<code>g</code> = 0 leaves it
out). Yaw is decoupled. The calculated parameters give the three undamped natural
frequencies with the frames held.</p>
<h2>Coupling with BogieFrame</h2>
<p>Displacement&ndash;displacement coupling: each frame's <code>y</code>, <code>yd</code>,
<code>psi</code>, <code>psid</code> go to <code>front_frame_*</code> (or
<code>rear_frame_*</code>), and <code>front_pivot_*</code> (or <code>rear_pivot_*</code>) go to
that frame's <code>carbody_*</code> inputs. Each side computes the secondary spring and damper
from both motions with its own copy of <code>ky2</code>, <code>cy2</code>, <code>kx2</code>,
<code>cx2</code>, <code>b2</code> (the same names and defaults in both FMUs: set them alike).
This is the usual coupling of a spring between two bodies: only motions cross the
connections, no unit needs the other's force at the same instant (no algebraic loop), and
the forces agree, equal and opposite, whenever both see the same motions. The outputs
<code>front_frame_force_y</code>, <code>front_frame_moment_z</code> (and rear) are the forces
on each frame, minus that frame's <code>carbody_force_y</code> and
<code>carbody_moment_z</code> for the same motions: a master may compare them to see the
coupling error of its step.</p>
<p>Default parameters: the Manchester benchmark's vehicle 1 (Iwnicki, Vehicle System Dynamics
30, 1998) for the mass (32 t), the pivot spacing (L = 9.5 m), the yaw inertia (its pitch
inertia, 1.97&times;10<sup>6</sup> kg&middot;m<sup>2</sup>; equal yaw inertia assumed) and the
vertical secondary suspension (430 kN/m, 20 kN&middot;s/m per side); the
<code>BogieFrame</code>'s lateral and longitudinal secondary suspension (so that default FMUs
couple consistently); assumed: roll inertia 56.8 t&middot;m<sup>2</sup>, h2 = 1 m.</p>
<h2>Numerics and interfaces</h2>
<p>The same FMI layer as <code>WheelsetHunting</code>: Dormand&ndash;Prince 5(4) under the
tolerance of <code>fmi2SetupExperiment</code>, Co-Simulation with input interpolation and
output derivatives, Model Exchange (seven states, no event indicators), FMU states with
serialization, directional derivatives from the analytical Jacobian.</p>
"#;
