//! The model-specific part of a machine FMU's documentation.

use std::path::Path;

use crate::description::Description;
use crate::fmu::machine::MachineModel;
use crate::model::machine::Machine;
use crate::model::mechanism;

/// Documentation fragment: sign convention, equations, mechanism drawings.
pub fn documentation_html(
    desc: &Description,
    resource_dir: Option<&Path>,
) -> Result<String, String> {
    let model = MachineModel::new(desc, resource_dir)?;
    let m = model.machine().ok_or("machine not built")?;
    let mut s = String::new();
    if desc.generic {
        s += GENERIC_DEFAULTS;
    }
    s += "<h2>Sign convention</h2><p>Pressures are absolute. Flows are positive <em>into</em> the machine at ports A, B and the case drain. \
          The shaft torque is the torque the shaft applies to the machine, positive in the direction of positive shaft speed. \
          With positive speed and positive swivel angle the pistons carry oil from A to B: as a pump, A is the inlet and B the outlet. \
          A positive swivel torque strokes the machine up (towards the max angle).</p>";
    s += "<h2>Swivel dynamics</h2><p><code>J_eff(&beta;) &beta;&#776; = T_setting + T_spring + T_pumping + T_pulsation + T_friction + T_stop</code>, \
          <code>J_eff = J + &Sigma; m_sp (dx/d&beta;)&sup2; + &Sigma; m_p s_&beta;&sup2;</code>. \
          Karnopp friction of the swivel bearing and the setting pistons' seals (one body, one stick-slip mode): moving, \
          <code>T_friction = -c &beta;&#775; - sign(&beta;&#775;) [T_c + (T_s - T_c) exp(-(&beta;&#775;/v_s)&sup2;)]</code> (Stribeck; \
          <code>friction.stribeck_speed</code> <code>v_s</code> = 0: <code>T_c</code> at once); stuck (velocity zero, or entering the stick band while \
          decelerating, both located events, and <code>|T_active| &le; T_s</code>), <code>T_friction = -T_active</code>. \
          From the operating point: <code>c = c_v + &Sigma; c_seal (dx/d&beta;)&sup2;</code>, \
          <code>T_c = T_c0 + &mu;_c r_b F_bearing + &Sigma; (F_c,seal + k_p |p - p_case|) |dx/d&beta;|</code>, \
          <code>T_s</code> likewise with <code>T_s0</code>, <code>&mu;_s</code> and <code>F_s,seal</code> (never below <code>T_c</code>); \
          the bearing load <code>F_bearing</code> (output <code>swivel.bearing_load</code>) adds the magnitudes of the pumping pistons' axial force \
          (<code>z/2 A (|p_A - p_case| + |p_B - p_case|)</code>, in <code>pistons</code> mode <code>A &Sigma; (p_i - p_case)</code>), \
          the setting pistons' and the servo spring's forces and <code>|Mx| / friction.bearing_span</code> (an upper bound: directions are not resolved). \
          With a pulsation ripple the internal step stays below a sixteenth of a piston pitch, so a short release is not stepped over. At an end stop (inelastic contact) <code>T_stop = -T_active</code> \
          while the active torque pushes into the stop; the angle never passes a stop by more than 1e-9 rad. Events are located in time to 1e-11 s.</p>";
    s += "<h2>Setting pistons and chambers</h2><p>Force along a piston's travel <code>x</code>: <code>F = s_sp [(p - p_case) A_control - (p_B - p_case) A_bias]</code>, \
          <code>p</code> the piston's chamber pressure (or system pressure). In <code>control_mode = measured_pressure</code> a chamber pressure is the input \
          <code>chamber_X.p_measured</code>. In <code>valve</code> mode the machine owns it: \
          chamber state <code>z</code> (the pressure while filled), <code>V = V0 + A_control x</code>, <code>Q_in = Q_PX - Q_XT - Q_leak</code>: \
          filled <code>dz/dt = K_eff(z)/V (Q_in - A_control dx/dt)</code>; below <code>fluid.p_release</code> the pressure stays there and the oil fills \
          <code>V_o = V exp((z - p_release)/K_ref)</code>, <code>dz/dt = K_ref (Q_in/V_o - (dV/dt)/V)</code>, <code>K_ref = K_eff(p_release)</code>, the rest \
          is the void (output <code>chamber_X.void_volume</code>); the void opening and closing are events. Oil mass <code>rho(p) V_o</code> (output \
          <code>chamber_X.oil_mass</code>) changes only by <code>rho Q_in</code>. <code>Q = Cd A sqrt(2/&rho;) dp / (dp&sup2; + dp_t&sup2;)^(1/4)</code> per metering edge, \
          <code>Q_leak = G (p - p_case) + Q_orifice(&pi; d_lub&sup2;/4, p - p_case)</code> (clearance leakage and lubrication orifice).</p>";
    s += &crate::components::volume::fluid_html();
    for sp in &m.pistons {
        s += &format!("<h3>Setting piston {}</h3>", sp.name);
        s += &sp.mechanism.equations_html();
        s += &mechanism::svg(
            sp.mechanism.as_ref(),
            m.beta_min,
            m.beta_max,
            &format!("setting piston {} mechanism", sp.name),
        );
    }
    if let Some(sp) = &m.spring {
        s += &sp.mechanism.equations_html();
        s += &mechanism::svg(
            sp.mechanism.as_ref(),
            m.beta_min,
            m.beta_max,
            "servo spring mechanism",
        );
    }
    s += &m.group.equations_html();
    s += &pulsation_html(m);
    s += "<h3>Ports and losses</h3><p>At a steady swivel angle: <code>Q_A = V&omega;/2&pi; - Q_x + Q_eA</code>, <code>Q_B = -V&omega;/2&pi; + Q_x + Q_eB</code>, <code>Q_case = -(Q_eA + Q_eB)</code>, \
          <code>Q_x = k_int (p_B - p_A) + V_c (p_B - p_A)/K |&omega;|/2&pi;</code>, <code>Q_e = k_ext (p - p_case)</code>; \
          <code>T = V (p_B - p_A)/2&pi; + T_f</code>, shaft friction <code>T_f</code> below. \
          Power balance <code>T&omega; + p_A Q_A + p_B Q_B + p_case Q_case = power.loss &ge; 0</code> in all four quadrants.</p>\
          <p>A moving swivel adds what it exchanges with the ports and the shaft: the swivel flow \
          <code>Q_sw = M_puls &beta;&#775; / |p_B - p_A|</code> into the pressurised port and out of the other (so <code>|p_B - p_A| Q_sw = M_puls &beta;&#775;</code>, \
          the work of the pulsation torque: the swivel's motion changes the pistons' volumes); the volume the setting pistons sweep under case pressure (<code>(A - A_bias) x&#775;</code> out of the case); \
          the setting chambers' leakage, which leaves through the case port; and the pistons' inertia seen from the shaft, \
          <code>T_pg = &Sigma; m (s&#776; - s<sub>&beta;</sub> &beta;&#776;) s<sub>&phi;</sub> + (&Sigma; m s<sub>&beta;</sub> s<sub>&phi;</sub>) &beta;&#776;</code>. \
          Then shaft + ports (setting chambers and control edges included) = losses + swivel friction + d/dt (kinetic + spring energy) + chamber compression power, \
          exactly, when <code>scale.setting_piston</code> is 1 (it scales a force without its flow), but for one term: the setting pistons' faces under port-B pressure do not draw their swept volume from port B yet (drawn, it destabilises the pressure compensator's undamped loop; it follows with the setting circuit's damping), so their work <code>p_B &times; swept volume rate</code> is missing. Output <code>power.swivel</code> = shaft + port power - <code>power.loss</code>.</p>";
    s += &shaft_friction_html(m);
    Ok(s)
}

/// The shaft friction law and this machine's starting torque at its rated
/// pressure difference, full displacement.
fn shaft_friction_html(m: &Machine) -> String {
    let l = &m.losses;
    let dp = m.p_rated;
    let (t_c, t_b) = l.dry_friction(dp);
    let t_hyd = m.group.displacement(m.beta_max).abs() * dp / std::f64::consts::TAU;
    let start = (t_hyd - t_b).max(0.0);
    format!(
        "<h3>Shaft friction and starting torque</h3><p>Coulomb torque <code>T_c = T_c0 + C_f V_max |p_B - p_A|/2&pi;</code> \
         (<code>losses.friction_coulomb</code>, <code>losses.friction_pressure</code>), breakaway torque \
         <code>T_b = max(T_c, T_b0 + C_b V_max |p_B - p_A|/2&pi;)</code> (<code>losses.friction_breakaway</code>, \
         <code>losses.friction_breakaway_pressure</code>). The shaft speed is an input, so at <code>&omega; = 0</code> static friction \
         holds the hydraulic torque <code>T_hyd = V (p_B - p_A)/2&pi;</code>: <code>T_f = -clamp(T_hyd, -T_b, T_b)</code>, and \
         <code>shaft_torque = T_hyd - clamp(T_hyd, -T_b, T_b)</code> is what the shaft must apply to hold the machine \
         (0 while <code>|T_hyd| &le; T_b</code>). Moving, <code>T_f = c_v &omega; + sign(&omega;) [r T_d + (1 - r) max(0, sign(&omega;) T_f(0))]</code>, \
         <code>T_d = T_c + (T_b - T_c) exp(-(&omega;/&omega;_s)&sup2;)</code> (Stribeck), <code>r = |&omega;|/sqrt(&omega;&sup2; + &omega;_s&sup2;)</code>, \
         <code>&omega;_s</code> = <code>losses.speed_smoothing</code>: every term opposes the motion (<code>T_f &omega; &ge; 0</code>, in \
         <code>power.loss_friction</code>), the torque is continuous except at <code>&omega; = 0</code>, where it steps by at most <code>T_b</code> \
         towards the holding value (monotone through zero: a load driven across zero is damped, not made to chatter, while the \
         communication step <code>h</code> keeps <code>h (c_v + 3 T_b/&omega;_s) &lt; J_load</code>). In <code>pistons</code> mode <code>T_hyd</code> \
         is the pistons' torque sum.</p><p><b>This machine</b> at the rated pressure difference {bar:.0} bar, full displacement: \
         breakaway torque <code>T_b</code> = {t_b:.1} N&middot;m (Coulomb {t_c:.1} N&middot;m) against a hydraulic torque of {t_hyd:.0} N&middot;m: \
         as a motor it starts with {start:.0} N&middot;m ({eff:.1} % starting efficiency); as a pump the starting friction adds up to <code>T_b</code> \
         to the hydraulic torque ({pump:.0} N&middot;m).</p>",
        bar = dp / 1e5,
        eff = if t_hyd > 0.0 { 100.0 * start / t_hyd } else { 0.0 },
        pump = t_hyd + t_b,
    )
}

/// What the Generic FMU's defaults are, and what does not follow a change.
const GENERIC_DEFAULTS: &str = "<h2>Defaults of the Generic FMU</h2><p>With nothing set, the Generic FMU is one machine, \
    the <b>PVplus 360</b>: its modules, geometry, losses, swivel, chambers and its pulsation table (pump and motor operation \
    alike, <code>pvplus_360_pulsation.csv</code>). The parameters of the modules it does not use (bent-axis flange, piston B, other \
    mechanisms) hold other library machines' values as starting points (their notes say which); they act only when a \
    <code>module.*</code> choice selects them, and the shared ones (<code>pumping_group.z</code>, <code>d_piston</code>, <code>Rb</code>, \
    the swivel range) stay the PVplus 360's until you set them. Set every parameter of the machine you want, as the \
    library's description files list them. The pulsation tables follow the pumping group (below); the loss coefficients, \
    inertias, springs and end stops do not: they stay the PVplus 360's on any geometry.</p>";

/// The pulsation section: where the tables come from, how they are read,
/// and the valve plate drawn with the piston pressure of the rated point.
fn pulsation_html(m: &Machine) -> String {
    let derived = m.tables.pump.as_ref().is_some_and(|t| t.grid.is_some());
    let mut s = String::from("<h3>Pressure pulsation</h3>");
    if derived {
        s += "<p><b>Tables derived from the piston model.</b> Each displacement chamber is filled and emptied through the cylinder port's \
              openings onto the kidneys (orifice law of the metering edges, laminar transition included), leaks through the piston gap \
              (<code>2 losses.leak_external / z</code> per piston) and follows the fluid model (free air, void below the release pressure); \
              its volume is <code>V = V_dead + A (s_max - s)</code>, <code>V_dead = losses.compression_volume / z</code>. At a steady point every \
              chamber runs the same cycle, shifted by <code>2&pi;/z</code>; <code>fmu-export pulsation-table</code> integrates one chamber to its steady \
              cycle at each node of a grid in swivel angle (0 to the largest), pressure difference (to the rated pressure above 1 bar absolute) \
              and speed (to the rated speed, positive rotation) and stores over one piston pitch the resultant force and the swivel moment by \
              virtual work, <code>M = -A &Sigma; (p<sub>i</sub> - p_low) &part;s<sub>i</sub>/&part;&beta;</code>, per pascal. Provenance <code>derived</code>; \
              the valve-plate geometry (<code>valve_plate.*</code>) is <code>assumed</code>: no manufacturer data.</p>\
              <p>Torque <code>T = s_pp |p_B - p_A| M(|&beta;|, |p_B - p_A|, |&omega;|, &phi;')</code>, interpolated linearly in shaft angle and \
              trilinearly between the nodes (held at the grid's ends; per pascal below the first pressure node). The pump table in pump \
              operation (computed with port B pressurised), the motor table in motor operation (computed with port A pressurised; a machine \
              without one uses its pump table). Port B pressurised: <code>&phi;' = &phi;</code>; port A pressurised: <code>&phi;' = &phi; + &pi;</code> \
              with the moment negated, exact at positive speed in all four quadrants since <code>s(-&beta;, &phi; + &pi;) = s(&beta;, &phi;)</code> and the valve plate \
              is symmetric under a half-turn. At negative speed the tables of positive speed are used (exact only for an unindexed valve plate). \
              A parameter the table depends on (its header's <code>derived_from</code> lines) set to another value makes the FMU derive its \
              tables anew at initialization (a few seconds).</p>";
        s += &valve_plate_svg(m);
    } else {
        s += "<p>The tables in use are not derived from the piston model: a cycle of force and point of application scaled with \
              <code>|p_B - p_A|</code>, read half a turn on with the point mirrored when port A is pressurised.</p>";
    }
    s += "<p><code>module.pulsation</code>: off, mean (period mean only, for long duty cycles) or table.</p>";
    s
}

/// The cylinder port's opening areas onto both kidneys and the piston
/// pressure of the pump cycle at the rated point, against the piston's
/// shaft angle (SVG).
fn valve_plate_svg(m: &Machine) -> String {
    use crate::model::valve_plate::Kidney;
    let inputs = m.table_inputs();
    let a = m.group.piston_area();
    let n = 720;
    let theta: Vec<f64> = (0..n).map(|k| 360.0 * k as f64 / n as f64).collect();
    let open = |k: Kidney| -> Vec<f64> {
        theta
            .iter()
            .map(|t| m.valve_plate.opening(k, t.to_radians(), a) * 1e6)
            .collect()
    };
    let (oa, ob) = (open(Kidney::A), open(Kidney::B));
    let pressure = inputs
        .cycle_at(false, inputs.beta_ref, inputs.dp_ref, inputs.w_ref)
        .map(|c| {
            (
                c.theta.iter().map(|t| t.to_degrees()).collect::<Vec<_>>(),
                c.flows.iter().map(|f| f.p / 1e5).collect::<Vec<_>>(),
            )
        })
        .unwrap_or_default();
    let (w, h, l, r, t, b) = (720.0, 300.0, 60.0, 60.0, 20.0, 40.0);
    let x = |d: f64| l + (w - l - r) * d / 360.0;
    let a_max = oa.iter().chain(&ob).fold(1e-12f64, |u, v| u.max(*v));
    let p_max = pressure.1.iter().fold(1.0f64, |u, v| u.max(*v)) * 1.05;
    let path = |xs: &[f64], ys: &[f64], top: f64| -> String {
        xs.iter()
            .zip(ys)
            .enumerate()
            .map(|(i, (xx, yy))| {
                format!(
                    "{}{:.1},{:.1}",
                    if i == 0 { "M" } else { " L" },
                    x(*xx),
                    h - b - (h - t - b) * yy / top
                )
            })
            .collect()
    };
    let mut s = format!("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" font-size=\"11\" font-family=\"sans-serif\">");
    s += &format!(
        "<rect x=\"{l}\" y=\"{t}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#888\"/>",
        w - l - r,
        h - t - b
    );
    for d in (0..=360).step_by(45) {
        s += &format!(
            "<text x=\"{:.1}\" y=\"{}\" text-anchor=\"middle\">{d}</text>",
            x(d as f64),
            h - b + 14.0
        );
    }
    s += &format!(
        "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">piston shaft angle from BDC [deg]</text>",
        (l + w - r) / 2.0,
        h - 6.0
    );
    s += &format!("<text x=\"12\" y=\"{}\" transform=\"rotate(-90 12 {})\" text-anchor=\"middle\" fill=\"#1f77b4\">opening area [mm2] (0 .. {:.1})</text>", h / 2.0, h / 2.0, a_max);
    s += &format!("<text x=\"{}\" y=\"{}\" transform=\"rotate(90 {} {})\" text-anchor=\"middle\" fill=\"#d62728\">piston pressure [bar] (0 .. {:.0})</text>", w - 14.0, h / 2.0, w - 14.0, h / 2.0, p_max);
    s += &format!(
        "<path d=\"{}\" fill=\"none\" stroke=\"#1f77b4\" stroke-dasharray=\"4 2\"/>",
        path(&theta, &oa, a_max)
    );
    s += &format!(
        "<path d=\"{}\" fill=\"none\" stroke=\"#1f77b4\"/>",
        path(&theta, &ob, a_max)
    );
    s += &format!(
        "<path d=\"{}\" fill=\"none\" stroke=\"#d62728\"/>",
        path(&pressure.0, &pressure.1, p_max)
    );
    s += "</svg>";
    s += &format!(
        "<p>Cylinder port onto kidney B (solid blue) and kidney A (dashed), and the piston pressure (red) of the pump cycle at {:.1} deg, \
         {:.0} bar above 1 bar absolute, {:.0} rpm. Valve plate: port {:.1} deg wide, land {:.1} deg, index {:.1} deg, relief grooves {:.1} deg \
         long ({:.2} mm2 at the kidney edge), port fully open {:.1} mm2; dead volume {:.2} cm3 per chamber.</p>",
        inputs.beta_ref.to_degrees(),
        inputs.dp_ref / 1e5,
        inputs.w_ref * 30.0 / std::f64::consts::PI,
        m.valve_plate.port_width.to_degrees(),
        m.valve_plate.land.to_degrees(),
        m.valve_plate.index.to_degrees(),
        m.valve_plate.groove_length.to_degrees(),
        m.valve_plate.groove_area_ratio * a * 1e6,
        m.valve_plate.port_area_ratio * a * 1e6,
        inputs.v_dead * 1e6
    );
    s
}
