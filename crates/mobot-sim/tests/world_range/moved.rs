//! A scenario moved across the world (shared by tests/world_range.rs and the world_range
//! example): its text translated, and the outcome of its run.

use mobot_sim::session::Session;

/// `text` with every world position moved by `(dx, dy)` mm (object frames move with their
/// objects: polygon points and centres of friction stay).
pub fn translated(text: &str, dx: f64, dy: f64) -> String {
    let mut t: toml::Table = toml::from_str(text).unwrap();
    fn shift(v: &mut toml::Value, dx: f64, dy: f64) {
        let a = v.as_array_mut().unwrap();
        for (i, d) in [(0, dx), (1, dy)] {
            let x = a[i].as_float().or(a[i].as_integer().map(|n| n as f64));
            a[i] = toml::Value::Float(x.unwrap() + d);
        }
    }
    let shift_all = |v: &mut toml::Value| {
        for p in v.as_array_mut().unwrap() {
            shift(p, dx, dy);
        }
    };
    for r in t
        .get_mut("robot")
        .and_then(|v| v.as_array_mut())
        .into_iter()
        .flatten()
    {
        shift(r.get_mut("pose").unwrap(), dx, dy);
        if let Some(p) = r.get_mut("params") {
            if let Some(path) = p.get_mut("path") {
                shift_all(path);
            }
            if let Some(plan) = p.get_mut("plan") {
                plan.as_array_mut().unwrap().iter_mut().for_each(shift_all);
            }
        }
    }
    for o in t
        .get_mut("object")
        .and_then(|v| v.as_array_mut())
        .into_iter()
        .flatten()
    {
        shift(o.get_mut("pose").unwrap(), dx, dy);
    }
    for w in t
        .get_mut("wall")
        .and_then(|v| v.as_array_mut())
        .into_iter()
        .flatten()
    {
        shift(w.get_mut("start").unwrap(), dx, dy);
        shift(w.get_mut("end").unwrap(), dx, dy);
    }
    if let Some(g) = t.get_mut("goal") {
        if let Some(r) = g.get_mut("reach") {
            shift(r, dx, dy);
        }
        if let Some(f) = g.get_mut("follow") {
            shift_all(f.get_mut("path").unwrap());
        }
    }
    emit(&t)
}

/// `t` as TOML text: tables as `[name]`, arrays of tables as `[[name]]`, everything below them
/// inline (toml's own writer is behind a feature this crate does not build).
fn emit(t: &toml::Table) -> String {
    fn inline(v: &toml::Value) -> String {
        match v {
            toml::Value::String(s) => format!("{s:?}"),
            toml::Value::Integer(n) => n.to_string(),
            toml::Value::Float(x) => format!("{x:?}"),
            toml::Value::Boolean(b) => b.to_string(),
            toml::Value::Array(a) => {
                let items: Vec<String> = a.iter().map(inline).collect();
                format!("[{}]", items.join(", "))
            }
            toml::Value::Table(t) => {
                let items: Vec<String> = t
                    .iter()
                    .map(|(k, v)| format!("{k} = {}", inline(v)))
                    .collect();
                format!("{{ {} }}", items.join(", "))
            }
            toml::Value::Datetime(d) => d.to_string(),
        }
    }
    let body = |t: &toml::Table| -> String {
        t.iter()
            .map(|(k, v)| format!("{k} = {}\n", inline(v)))
            .collect()
    };
    let mut out = String::new();
    let mut tables = String::new();
    for (k, v) in t {
        match v {
            toml::Value::Table(sub) => tables += &format!("[{k}]\n{}", body(sub)),
            toml::Value::Array(a) if a.iter().all(toml::Value::is_table) && !a.is_empty() => {
                for e in a {
                    tables += &format!("[[{k}]]\n{}", body(e.as_table().unwrap()));
                }
            }
            v => out += &format!("{k} = {}\n", inline(v)),
        }
    }
    out + &tables
}

/// The scenario's run: whether it met its goal, and how far its goal's object turned, degrees.
pub fn outcome(text: &str, seed: u64) -> (bool, f64) {
    let mut s =
        Session::from_text("moved.toml", text, Some(seed)).unwrap_or_else(|e| panic!("{e}"));
    let summary = s.run().unwrap();
    let object = s.scenario().goal.as_ref().unwrap().object.clone().unwrap();
    let turned = summary
        .objects
        .iter()
        .find(|o| o.name == object)
        .unwrap()
        .turned;
    (summary.success, turned)
}
