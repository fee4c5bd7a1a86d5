//! The monolithic bogie's page of `documentation/index.html`.

/// The monolithic bogie FMU's page.
pub const PAGE: &str = r#"
<h1>BogieHunting: a two-axle bogie as one unit</h1>
<h2>Model</h2>
<p>Two wheelsets of <code>WheelsetHunting</code> (eq. 1&ndash;4, with their dampers and the
contact options) on the frame of <code>BogieFrame</code>, integrated as one system of 15
states: each wheelset's <i>y</i>, <i>y&#775;</i>, <i>&psi;</i>, <i>&psi;&#775;</i> and
dissipated energy, and the frame's. The front wheelset sits at x = +a, the rear one at
x = &minus;a; each sees the frame's motion there, and its suspension's reactions load the
frame. Each wheelset has its own parameters (<code>front.chi</code>, <code>rear.chi</code>, ...),
the frame its own (<code>frame.mass</code>, ...), with the same meaning, ranges and defaults
as in the two single FMUs.</p>
<p>The track under each wheelset is an input (<code>front.track_y</code>,
<code>rear.track_y</code> and their rates). On one alignment the rear wheelset meets it
2a/v after the front one: the master feeds it so, as <code>bogie-reference</code> does.</p>
<p>It is the reference for co-simulations of two <code>WheelsetHunting</code> and one
<code>BogieFrame</code> FMUs, and the fast path when no part of the bogie is swapped out.</p>
<h2>Numerics and interfaces</h2>
<p>The same FMI layer and integrator as <code>WheelsetHunting</code>: Co-Simulation with
input interpolation and output derivatives, Model Exchange (15 states, 12 event indicators:
the kinks of each wheelset's dampers, flange and creep saturation), FMU states with
serialization, directional and adjoint derivatives from the analytical Jacobian.</p>
"#;
