//! A unit FMU's description resolved: its parts, where every part input
//! gets its value (a unit input, the machine, another part), the unit's
//! variable registry (each part's variables under the part's name, the
//! internally fed inputs left out) and its ModelStructure, derived from the
//! parts' own dependencies through the internal connections.

use std::collections::{BTreeMap, BTreeSet, HashMap};
use std::path::Path;

use crate::description::{BuildError, Description, UnitPart};
use crate::fmu::unit::part::{build_part, CircuitPart};
use crate::fmu::unit::signals::{MachineInput, MachineSignal};
use crate::registry::{
    Causality, EnumType, Registry, Store, VarSpec, VarType, Variable, INPUT_RANGE,
};
use crate::units;

/// A part of the unit: the machine or component `i`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PartId {
    Machine,
    Comp(usize),
}

/// Where a component input gets its value during a step.
#[derive(Debug, Clone, Copy)]
pub enum Source {
    /// Unit real slot `slot`, plus unit real slot `plus` if given.
    Unit { slot: usize, plus: Option<usize> },
    /// A machine output: the signal, and its slot in the machine's values.
    Machine { sig: MachineSignal, slot: usize },
    /// Output `o` of component `c`.
    Part { c: usize, o: usize },
}

/// A value copied between the unit's store and a part's.
#[derive(Debug, Clone, Copy)]
pub struct Link {
    pub part: PartId,
    pub store: Store,
    pub part_slot: usize,
    pub unit_slot: usize,
    /// Unit -> part (parameters, exported inputs); else part -> unit.
    pub to_part: bool,
}

/// How a unit's parts are wired, with slots resolved.
#[derive(Debug, Clone)]
pub struct Layout {
    pub machine_name: String,
    pub comp_names: Vec<String>,
    /// Per component, per input (in its declared order).
    pub comp_inputs: Vec<Vec<Source>>,
    /// Components in an order in which every direct feed-through input is
    /// computed before it is read.
    pub order: Vec<usize>,
    /// Machine inputs a component output sets: (input, its slot in the
    /// machine's values, component, output).
    pub machine_feeds: Vec<(MachineInput, usize, usize, usize)>,
    /// Machine inputs a unit input sets: (machine real slot, source).
    pub machine_sets: Vec<(usize, Source)>,
    pub links: Vec<Link>,
    /// First state of each component in the circuit's state vector.
    pub offsets: Vec<usize>,
    pub nx: usize,
}

/// A unit description resolved: its registry, wiring, the machine's
/// description and the components.
pub struct Assembly {
    pub registry: Registry,
    pub layout: Layout,
    pub machine: Description,
    pub parts: Vec<Box<dyn CircuitPart>>,
}

/// Where a part input is fed from, by name (before slots exist).
#[derive(Debug, Clone)]
enum Feed {
    Unit { name: String, plus: Option<String> },
    Comp { c: usize, out: String },
    Machine { out: String },
}

/// A part's description with the unit's module and parameter overrides.
fn part_description(name: &str, part: &UnitPart) -> Result<Description, String> {
    let mut d = match &part.description {
        Some(d) => (**d).clone(),
        None => {
            return Err(format!(
                "field 'parts.{name}': no description; the packer inlines the file its 'model' names ({})",
                part.model.as_deref().unwrap_or("none given")
            ))
        }
    };
    d.modules.extend(part.modules.clone());
    d.parameters.extend(part.parameters.clone());
    Ok(d)
}

/// The wiring being resolved, with the parts' registries.
struct Wiring<'a> {
    machine_name: String,
    machine_reg: &'a Registry,
    comp_names: Vec<String>,
    parts: &'a [Box<dyn CircuitPart>],
    feeds: HashMap<(PartId, String), Feed>,
}

impl Wiring<'_> {
    fn reg(&self, p: PartId) -> &Registry {
        match p {
            PartId::Machine => self.machine_reg,
            PartId::Comp(c) => self.parts[c].registry(),
        }
    }

    fn name(&self, p: PartId) -> &str {
        match p {
            PartId::Machine => &self.machine_name,
            PartId::Comp(c) => &self.comp_names[c],
        }
    }

    /// `part.variable` split and found, with the variable's causality.
    fn find(&self, full: &str) -> Result<(PartId, String, Causality), String> {
        let (pn, var) = full
            .split_once('.')
            .ok_or_else(|| format!("'{full}' is not 'part.variable'"))?;
        let p = if pn == self.machine_name {
            PartId::Machine
        } else {
            let c = self
                .comp_names
                .iter()
                .position(|n| n == pn)
                .ok_or_else(|| {
                    format!(
                        "'{full}': no part '{pn}' (parts: {}, {})",
                        self.machine_name,
                        self.comp_names.join(", ")
                    )
                })?;
            PartId::Comp(c)
        };
        let v = self.reg(p).by_name(var).ok_or_else(|| {
            let names: Vec<String> = self
                .reg(p)
                .variables
                .iter()
                .map(|v| v.name.clone())
                .collect();
            format!(
                "'{full}': part '{pn}' has no variable '{var}'{}",
                crate::suggest::did_you_mean(var, &names)
            )
        })?;
        Ok((p, var.to_string(), v.causality))
    }

    fn feed(&mut self, to: &str, f: Feed) -> Result<(), String> {
        let (p, var, caus) = self.find(to)?;
        if caus != Causality::Input {
            return Err(format!("'{to}' is not an input"));
        }
        if p == PartId::Machine && MachineInput::of_name(&var).is_none() {
            return Err(format!("internal: machine input '{var}' has no field"));
        }
        if self.feeds.insert((p, var), f).is_some() {
            return Err(format!("'{to}' is fed twice"));
        }
        Ok(())
    }

    fn connect(&mut self, conn: &str) -> Result<(), String> {
        let (from, to) = conn
            .split_once("->")
            .ok_or_else(|| format!("connection '{conn}' is not 'part.output -> part.input'"))?;
        let (from, to) = (from.trim(), to.trim());
        let (p, out, caus) = self.find(from)?;
        if caus != Causality::Output {
            return Err(format!("connection '{conn}': '{from}' is not an output"));
        }
        let (q, _, _) = self.find(to)?;
        let feed = match (p, q) {
            (PartId::Machine, PartId::Machine) => {
                return Err(format!("connection '{conn}': the machine feeds itself"))
            }
            (PartId::Machine, _) => {
                if MachineSignal::of_name(&out).is_none() {
                    return Err(format!(
                        "connection '{conn}': a part inside a unit can read the machine's {}, not '{out}'",
                        MachineSignal::names()
                    ));
                }
                Feed::Machine { out }
            }
            (PartId::Comp(c), _) => Feed::Comp { c, out },
        };
        self.feed(to, feed)
            .map_err(|e| format!("connection '{conn}': {e}"))
    }

    fn inputs_of(&self, p: PartId, out: &str, initial: bool) -> Vec<String> {
        match self.reg(p).by_name(out) {
            Some(v) if initial => v
                .depends_on
                .iter()
                .chain(&v.initial_depends_on)
                .cloned()
                .collect(),
            Some(v) => v.depends_on.clone(),
            None => Vec::new(),
        }
    }

    /// The unit inputs output `out` of part `p` depends on directly (or in
    /// Initialization Mode), through the internal connections; an error
    /// names the chain of a direct feed-through loop.
    fn deps(
        &self,
        p: PartId,
        out: &str,
        initial: bool,
        stack: &mut Vec<String>,
    ) -> Result<BTreeSet<String>, String> {
        let key = format!("{}.{out}", self.name(p));
        if stack.contains(&key) {
            stack.push(key);
            return Err(format!(
                "a direct feed-through loop inside the unit: {}",
                stack.join(" -> ")
            ));
        }
        stack.push(key);
        let mut set = BTreeSet::new();
        for i in self.inputs_of(p, out, initial) {
            match self.feeds.get(&(p, i.clone())) {
                Some(Feed::Unit { name, plus }) => {
                    set.insert(name.clone());
                    set.extend(plus.clone());
                }
                Some(Feed::Comp { c, out }) => {
                    set.extend(self.deps(PartId::Comp(*c), out, initial, stack)?)
                }
                Some(Feed::Machine { out }) => {
                    set.extend(self.deps(PartId::Machine, out, initial, stack)?)
                }
                None => {}
            }
        }
        stack.pop();
        Ok(set)
    }

    /// Whether component output `out` needs a machine signal that is known
    /// only after the machine's inputs (through direct feed-through).
    fn needs_flows(&self, c: usize, out: &str) -> Option<String> {
        for i in self.inputs_of(PartId::Comp(c), out, false) {
            match self.feeds.get(&(PartId::Comp(c), i)) {
                Some(Feed::Machine { out: m })
                    if !MachineSignal::of_name(m).is_some_and(|s| s.state_only()) =>
                {
                    return Some(format!("{}.{m}", self.machine_name));
                }
                Some(Feed::Comp { c: c2, out: o2 }) => {
                    if let Some(s) = self.needs_flows(*c2, o2) {
                        return Some(s);
                    }
                }
                _ => {}
            }
        }
        None
    }

    /// Components ordered so that each direct feed-through input is
    /// computed first (the graph is acyclic once `deps` found no loop).
    fn order(&self) -> Vec<usize> {
        let n = self.parts.len();
        let before = |c: usize| -> BTreeSet<usize> {
            let mut s = BTreeSet::new();
            for o in self.parts[c].output_names() {
                for i in self.inputs_of(PartId::Comp(c), &o, false) {
                    if let Some(Feed::Comp { c: c2, .. }) = self.feeds.get(&(PartId::Comp(c), i)) {
                        s.insert(*c2);
                    }
                }
            }
            s
        };
        let mut done: Vec<usize> = Vec::with_capacity(n);
        while done.len() < n {
            let next = (0..n).find(|c| {
                !done.contains(c) && before(*c).iter().all(|b| done.contains(b) || b == c)
            });
            match next {
                Some(c) => done.push(c),
                None => break,
            }
        }
        done
    }
}

/// A part variable as a unit variable named `name`, its enumeration type
/// moved by `enum_offset`.
fn spec_of(v: &Variable, name: String, enum_offset: usize) -> VarSpec {
    let var_type = match v.var_type {
        VarType::Enumeration(i) => VarType::Enumeration(i + enum_offset),
        t => t,
    };
    VarSpec {
        name,
        var_type,
        causality: v.causality,
        variability: v.variability,
        initial: v.initial,
        unit: v.unit,
        display_unit: v.display_unit,
        description: v.description.clone(),
        start: v.start.clone(),
        min: v.min,
        max: v.max,
        provenance: v.provenance,
        provenance_note: v.provenance_note.clone(),
        group: v.group.clone(),
        depends_on: Vec::new(),
        initial_depends_on: Vec::new(),
    }
}

/// The unit's own input declared in the description.
fn unit_input_spec(name: &str, ui: &crate::description::UnitInput) -> Result<VarSpec, String> {
    let unit = units::lookup(&ui.unit)
        .ok_or_else(|| format!("field 'inputs.{name}.unit': unknown unit '{}'", ui.unit))?;
    if !(ui.min <= ui.start && ui.start <= ui.max) {
        return Err(format!(
            "field 'inputs.{name}': start {} outside [min {}, max {}]",
            ui.start, ui.min, ui.max
        ));
    }
    let mut s = VarSpec::input(name, unit.name, ui.start, (ui.min, ui.max), &ui.description);
    if let Some(d) = &ui.display_unit {
        let du = unit.displays.iter().find(|x| x.name == d).ok_or_else(|| {
            format!(
                "field 'inputs.{name}.display_unit': '{d}' is not a display unit of {} (allowed: {})",
                unit.name,
                unit.displays.iter().map(|x| x.name).collect::<Vec<_>>().join(", ")
            )
        })?;
        s = s.display(du.name);
    }
    Ok(s)
}

/// Resolve a unit description. `resource_dir` holds the machine's
/// resources (its pulsation tables).
pub fn assemble(desc: &Description, resource_dir: Option<&Path>) -> Result<Assembly, BuildError> {
    let mut machine: Option<(String, Description)> = None;
    let (mut comp_names, mut parts) = (Vec::new(), Vec::new());
    for (name, part) in &desc.parts {
        if name.contains('.') || name.is_empty() {
            return Err(BuildError::other(format!(
                "field 'parts.{name}': a part name is a word without '.'"
            )));
        }
        let d = part_description(name, part).map_err(BuildError::other)?;
        let built = |e: BuildError| BuildError::other(format!("part '{name}': {e}"));
        if d.kind == "machine" {
            if let Some((m, _)) = &machine {
                return Err(BuildError::other(format!(
                    "field 'parts': a unit holds one machine ('{m}' and '{name}' given)"
                )));
            }
            machine = Some((name.clone(), d));
        } else {
            parts.push(build_part(&d).map_err(built)?);
            comp_names.push(name.clone());
        }
    }
    if parts.len() > crate::fmu::unit::circuit::MAX_PARTS {
        return Err(BuildError::other(format!(
            "field 'parts': at most {} parts besides the machine",
            crate::fmu::unit::circuit::MAX_PARTS
        )));
    }
    let Some((machine_name, mdesc)) = machine else {
        return Err(BuildError::other(
            "field 'parts': a unit holds one machine (kind 'machine'); none given",
        ));
    };
    let machine_reg = crate::fmu::machine::registry(&mdesc, resource_dir)
        .map_err(|e| BuildError::other(format!("part '{machine_name}': {e}")))?;
    let valve_mode = mdesc.modules.get("control_mode").map(String::as_str) == Some("valve");
    let (registry, layout) = wire(
        desc,
        machine_name,
        &machine_reg,
        valve_mode,
        comp_names,
        &parts,
    )?;
    Ok(Assembly {
        registry,
        layout,
        machine: mdesc,
        parts,
    })
}

/// The wiring, the unit registry and the resolved layout.
fn wire(
    desc: &Description,
    machine_name: String,
    machine_reg: &Registry,
    valve_mode: bool,
    comp_names: Vec<String>,
    parts: &[Box<dyn CircuitPart>],
) -> Result<(Registry, Layout), BuildError> {
    let mut w = Wiring {
        machine_name,
        machine_reg,
        comp_names,
        parts,
        feeds: HashMap::new(),
    };
    let mut errors = Vec::new();
    for c in &desc.connections {
        if let Err(e) = w.connect(c) {
            errors.push(format!("field 'connections': {e}"));
        }
    }
    let mut specs = Vec::new();
    for (name, ui) in &desc.inputs {
        match unit_input_spec(name, ui) {
            Ok(s) => specs.push(s),
            Err(e) => errors.push(e),
        }
        if let Some(p) = &ui.plus {
            if !desc.inputs.contains_key(p) {
                errors.push(format!(
                    "field 'inputs.{name}.plus': '{p}' is not a unit input"
                ));
            }
        }
        for to in &ui.to {
            let f = Feed::Unit {
                name: name.clone(),
                plus: ui.plus.clone(),
            };
            if let Err(e) = w.feed(to, f) {
                errors.push(format!("field 'inputs.{name}.to': {e}"));
            }
        }
    }
    let metered = w
        .feeds
        .keys()
        .any(|(p, i)| *p == PartId::Machine && i.starts_with("valve.area"));
    if metered && !valve_mode {
        errors.push(format!(
            "field 'parts.{}.modules': a part meters the machine's setting chambers (valve.area_*), so the machine needs \"control_mode\": \"valve\"",
            w.machine_name
        ));
    }
    if !errors.is_empty() {
        return Err(BuildError::other(errors.join("\n")));
    }
    // a metered machine stays in valve mode: its control mode and the
    // measured chamber pressures (unused there) are not unit variables, so
    // the chamber pressures a controller reads are the machine's states
    let fixed = |p: PartId, v: &str| {
        metered
            && p == PartId::Machine
            && (v == "module.control_mode" || v.ends_with(".p_measured"))
    };
    let all: Vec<PartId> = std::iter::once(PartId::Machine)
        .chain((0..parts.len()).map(PartId::Comp))
        .collect();
    // the part inputs nothing feeds become unit inputs under their part's name
    let mut exported = BTreeSet::new();
    for &p in &all {
        let free: Vec<String> = w
            .reg(p)
            .variables
            .iter()
            .filter(|v| {
                v.causality == Causality::Input && !w.feeds.contains_key(&(p, v.name.clone()))
            })
            .filter(|v| !fixed(p, &v.name))
            .map(|v| v.name.clone())
            .collect();
        for v in free {
            let name = format!("{}.{v}", w.name(p));
            exported.insert((w.name(p).to_string(), v.clone()));
            w.feeds.insert((p, v), Feed::Unit { name, plus: None });
        }
    }
    let mut enum_types: Vec<EnumType> = Vec::new();
    for &p in &all {
        let reg = w.reg(p);
        let offset = enum_types.len();
        // each part's last type is its input-range policy: the unit has its own
        let own = reg.enum_types.len().saturating_sub(1);
        enum_types.extend(reg.enum_types[..own].iter().cloned());
        for v in &reg.variables {
            let fed = v.causality == Causality::Input
                && !exported.contains(&(w.name(p).to_string(), v.name.clone()));
            if v.name == INPUT_RANGE || fed || fixed(p, &v.name) {
                continue;
            }
            let mut s = spec_of(v, format!("{}.{}", w.name(p), v.name), offset);
            if v.causality == Causality::Output {
                let mut stack = Vec::new();
                let d = w
                    .deps(p, &v.name, false, &mut stack)
                    .map_err(BuildError::other)?;
                let di = w
                    .deps(p, &v.name, true, &mut stack)
                    .map_err(BuildError::other)?;
                s.initial_depends_on = di.difference(&d).cloned().collect();
                s.depends_on = d.into_iter().collect();
            }
            specs.push(s);
        }
    }
    let names: BTreeSet<&str> = enum_types.iter().map(|e| e.name.as_str()).collect();
    if names.len() != enum_types.len() {
        return Err(BuildError::other(
            "internal: two parts declare enumeration types of the same name",
        ));
    }
    let registry =
        Registry::build(specs, enum_types).map_err(|e| BuildError::other(e.to_string()))?;
    let layout = resolve(&w, &registry, &all, &fixed)?;
    Ok((registry, layout))
}

/// Slots for the wiring, the value links and the evaluation order.
fn resolve(
    w: &Wiring,
    registry: &Registry,
    all: &[PartId],
    fixed: &dyn Fn(PartId, &str) -> bool,
) -> Result<Layout, BuildError> {
    let slot = |n: &str| {
        registry
            .slot(n)
            .ok_or_else(|| BuildError::other(format!("internal: no unit variable {n}")))
    };
    let unit_source = |name: &str, plus: &Option<String>| -> Result<Source, BuildError> {
        Ok(Source::Unit {
            slot: slot(name)?,
            plus: plus.as_deref().map(slot).transpose()?,
        })
    };
    let mut comp_inputs = Vec::new();
    let mut machine_feeds = Vec::new();
    for (c, part) in w.parts.iter().enumerate() {
        let mut srcs = Vec::new();
        for i in part.input_names() {
            srcs.push(match w.feeds.get(&(PartId::Comp(c), i.clone())) {
                Some(Feed::Unit { name, plus }) => unit_source(name, plus)?,
                Some(Feed::Comp { c: c2, out }) => Source::Part {
                    c: *c2,
                    o: output_index(w.parts[*c2].as_ref(), out)?,
                },
                Some(Feed::Machine { out }) => Source::Machine {
                    sig: MachineSignal::of_name(out)
                        .ok_or_else(|| BuildError::other(format!("internal: signal {out}")))?,
                    slot: w
                        .machine_reg
                        .slot(out)
                        .ok_or_else(|| BuildError::other(format!("internal: no machine {out}")))?,
                },
                None => return Err(BuildError::other(format!("internal: {i} not fed"))),
            });
        }
        comp_inputs.push(srcs);
    }
    let mut machine_sets = Vec::new();
    for v in &w.machine_reg.variables {
        if v.causality != Causality::Input
            || v.var_type.store() != Store::Real
            || fixed(PartId::Machine, &v.name)
        {
            continue;
        }
        let mi = MachineInput::of_name(&v.name).ok_or_else(|| {
            BuildError::other(format!("internal: machine input '{}' has no field", v.name))
        })?;
        match w.feeds.get(&(PartId::Machine, v.name.clone())) {
            Some(Feed::Unit { name, plus }) => {
                machine_sets.push((v.slot, unit_source(name, plus)?))
            }
            Some(Feed::Comp { c, out }) => {
                if let Some(sig) = w.needs_flows(*c, out) {
                    return Err(BuildError::other(format!(
                        "{}.{out} feeds the machine's {} but depends directly on {sig}, which the solver knows only after the machine's inputs; a controller feeding the machine may read swivel_angle, swivel_velocity and the chamber pressures directly",
                        w.comp_names[*c], v.name
                    )));
                }
                machine_feeds.push((mi, v.slot, *c, output_index(w.parts[*c].as_ref(), out)?));
            }
            _ => {
                return Err(BuildError::other(format!(
                    "internal: machine {} not fed",
                    v.name
                )))
            }
        }
    }
    let mut links = Vec::new();
    for &p in all {
        let reg = w.reg(p);
        for v in &reg.variables {
            let Some(u) = registry.by_name(&format!("{}.{}", w.name(p), v.name)) else {
                continue;
            };
            links.push(Link {
                part: p,
                store: v.var_type.store(),
                part_slot: v.slot,
                unit_slot: u.slot,
                to_part: matches!(v.causality, Causality::Parameter | Causality::Input),
            });
        }
    }
    let mut offsets = Vec::new();
    let mut nx = 0;
    for part in w.parts {
        offsets.push(nx);
        nx += part.n_states();
    }
    Ok(Layout {
        machine_name: w.machine_name.clone(),
        comp_names: w.comp_names.clone(),
        comp_inputs,
        order: w.order(),
        machine_feeds,
        machine_sets,
        links,
        offsets,
        nx,
    })
}

fn output_index(part: &dyn CircuitPart, out: &str) -> Result<usize, BuildError> {
    part.output_names()
        .iter()
        .position(|n| n == out)
        .ok_or_else(|| BuildError::other(format!("internal: no output {out}")))
}

/// The parts a description names, for the packer: part name -> model
/// identifier of its description file.
pub fn part_models(desc: &Description) -> BTreeMap<String, String> {
    desc.parts
        .iter()
        .filter_map(|(n, p)| p.model.clone().map(|m| (n.clone(), m)))
        .collect()
}
