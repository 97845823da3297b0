//! The documentation fragment of a unit FMU: its parts, internal
//! connections and inputs, then each part's own equations.

use std::path::Path;

use crate::description::Description;
use crate::fmu::unit::layout::assemble;

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// HTML fragment of a unit description.
pub fn documentation_html(
    desc: &Description,
    resource_dir: Option<&Path>,
) -> Result<String, String> {
    assemble(desc, resource_dir).map_err(|e| e.to_string())?;
    let mut s = String::from(
        "<h2>Unit</h2><p>A machine and its control in one FMU, integrated in one solver (the monolithic coupling of the \
         system studies' references): no coupling error at any communication step. Every part's variables carry the part's \
         name (<code>pump.swivel_angle</code>, <code>mmc.spool.position</code>); the part inputs fed inside the unit are not \
         inputs of the FMU, those nothing feeds are, under their part's name.</p><h3>Parts</h3><table><tr><th>part</th><th>kind</th><th>model</th><th>title</th></tr>",
    );
    for (name, p) in &desc.parts {
        let d = p.description.as_deref();
        s += &format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td></tr>",
            esc(name),
            esc(d.map_or("", |d| d.kind.as_str())),
            esc(d.map_or("", |d| d.model_identifier.as_str())),
            esc(d.map_or("", |d| d.title.as_str()))
        );
    }
    s += "</table><h3>Internal connections</h3><ul>";
    for c in &desc.connections {
        s += &format!("<li><code>{}</code></li>", esc(c));
    }
    s += "</ul><h3>Inputs of the unit</h3><table><tr><th>input</th><th>unit</th><th>feeds</th><th>description</th></tr>";
    for (name, i) in &desc.inputs {
        let plus = i
            .plus
            .as_ref()
            .map(|p| format!(" (plus <code>{}</code>)", esc(p)))
            .unwrap_or_default();
        s += &format!(
            "<tr><td><code>{}</code></td><td>{}</td><td><code>{}</code>{plus}</td><td>{}</td></tr>",
            esc(name),
            esc(&i.unit),
            esc(&i.to.join(", ")),
            esc(&i.description)
        );
    }
    s += "</table>";
    for (name, p) in &desc.parts {
        if let Some(d) = p.description.as_deref() {
            let mut d = d.clone();
            d.modules.extend(p.modules.clone());
            d.parameters.extend(p.parameters.clone());
            let frag = crate::models::documentation_html(&d, resource_dir)?;
            s += &format!(
                "<h2>Part <code>{}</code>: {}</h2>",
                esc(name),
                esc(&d.title)
            );
            s += &frag.replace("<h2>", "<h3>").replace("</h2>", "</h3>");
        }
    }
    Ok(s)
}
