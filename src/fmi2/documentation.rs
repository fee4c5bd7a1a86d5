//! `documentation/index.html` of the `.fmu`: equations, variables (from the same table as
//! `modelDescription.xml`) and the errata of the paper.

use super::model::FmuModel;
use super::model_description::{guid, DEFAULT_TOLERANCE};

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The wheelset FMU's page: title, equations, numerics, errata.
pub const WHEELSET: &str = r#"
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

/// The bogie-frame FMU's page.
pub const FRAME: &str = r#"
<h1>BogieFrame: the frame of a two-axle bogie, for co-simulation with two wheelsets</h1>
<h2>Model</h2>
<p>The frame of a bogie, lateral displacement <i>y</i> and yaw <i>&psi;</i> of its centre,
joined to a carbody taken as fixed by the secondary suspension: one spring and one damper per
side in each direction, at lateral distance &plusmn;b2. Its inputs are the suspension reactions
of its two wheelsets (the <code>frame_force_y</code> and <code>frame_moment_z</code> outputs of
two <code>WheelsetHunting</code> FMUs); its outputs are the frame motion at each wheelset, the
<code>frame_*</code> inputs of those FMUs. The front wheelset sits at x = +a, the rear one at
x = &minus;a.</p>
<p>m<sub>f</sub> y&#776; = F<sub>front</sub> + F<sub>rear</sub> &minus; 2 k<sub>y2</sub> y &minus; 2 c<sub>y2</sub> y&#775;<br>
I<sub>fz</sub> &psi;&#776; = M<sub>front</sub> + M<sub>rear</sub> + a (F<sub>front</sub> &minus; F<sub>rear</sub>)
&minus; 2 b2<sup>2</sup> (k<sub>x2</sub> &psi; + c<sub>x2</sub> &psi;&#775;)<br>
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

/// The monolithic bogie FMU's page.
pub const BOGIE: &str = r#"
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

/// The page of model `M`, complete.
pub fn documentation_html<M: FmuModel>() -> String {
    let info = &M::INFO;
    let mut html = format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <title>{}</title>\n<style>body{{font-family:sans-serif;max-width:60em;\
         margin:auto}}table{{border-collapse:collapse}}td,th{{border:1px solid #999;padding:2px 6px;\
         text-align:left}}</style>\n</head>\n<body>\n",
        info.identifier
    );
    html.push_str(info.documentation);
    html.push_str(&format!(
        "<h2>Run</h2>\n<p>FMI 2.0 Co-Simulation and Model Exchange, GUID <code>{}</code>. \
         Default experiment: 0 to {} s, tolerance {DEFAULT_TOLERANCE:e}, communication step \
         {} s.</p>\n",
        guid::<M>(),
        info.default_stop_time,
        info.default_step_size
    ));
    html.push_str(
        "<h2>Variables</h2>\n<table>\n<tr><th>name</th><th>value reference</th>\
         <th>causality</th><th>variability</th><th>unit</th><th>start</th><th>range</th>\
         <th>description</th></tr>\n",
    );
    for v in M::variables() {
        let range = match (v.min, v.max) {
            (Some(a), Some(b)) => format!("[{a}, {b}]"),
            (Some(a), None) => format!("&ge; {a}"),
            (None, Some(b)) => format!("&le; {b}"),
            (None, None) => String::new(),
        };
        html.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>\
             <td>{}</td><td>{}</td></tr>\n",
            escape(v.name),
            v.vr,
            v.causality.as_str(),
            v.variability.as_str(),
            escape(v.unit.unwrap_or("")),
            v.start().map(|s| s.to_string()).unwrap_or_default(),
            range,
            escape(v.description)
        ));
    }
    html.push_str("</table>\n");
    html.push_str(&format!(
        "<h2>Licenses</h2>\n<p>Version {}. This FMU is under the MIT license: \
         <a href=\"licenses/LICENSE.txt\">licenses/LICENSE.txt</a>. Its binaries link Rust \
         crates whose notices travel with it: \
         <a href=\"licenses/third-party.html\">licenses/third-party.html</a>.</p>\n",
        env!("CARGO_PKG_VERSION")
    ));
    html.push_str("</body>\n</html>\n");
    html
}
