//! `documentation/index.html` of the `.fmu`: the model's own page (equations, numerics,
//! errata; [`ModelInfo::documentation`](super::model::ModelInfo), in its folder of
//! [`crate::fmus`]), then its variables from the same table as `modelDescription.xml`.

use super::model::FmuModel;
use super::simulation::DEFAULT_TOLERANCE;

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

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
        M::guid(),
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
