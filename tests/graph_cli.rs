//! `mobot graph` and `mobot resources` as a user runs them: the DOT on stdout parses as a
//! digraph with the circuit's vertices, the SVG is well-formed XML naming them, an unknown
//! circuit is bad input (exit 2) naming the valid ones, and `resources --json` has a row per
//! circuit with zero bits for the report's protocols and bits for the communicating variant.

use std::path::PathBuf;
use std::process::{Command, Output};

use mobot_circuits::graph::{CircuitGraph, VertexKind};
use serde_json::Value;

fn mobot(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_mobot"))
        .args(args)
        .output()
        .expect("the mobot binary runs")
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("graph_cli-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// DOT's tokens, as far as the graphs use them.
#[derive(Debug, PartialEq)]
enum Tok {
    Id(String),
    Sym(&'static str),
}

fn tokens(dot: &str) -> Vec<Tok> {
    let mut out = Vec::new();
    let mut cs = dot.chars().peekable();
    while let Some(c) = cs.next() {
        match c {
            c if c.is_whitespace() => {}
            '"' => {
                let mut s = String::new();
                loop {
                    match cs.next().expect("a quoted string ends") {
                        '\\' => s.push(cs.next().expect("an escape has a character")),
                        '"' => break,
                        c => s.push(c),
                    }
                }
                out.push(Tok::Id(s));
            }
            '-' if cs.peek() == Some(&'>') => {
                cs.next();
                out.push(Tok::Sym("->"));
            }
            '{' => out.push(Tok::Sym("{")),
            '}' => out.push(Tok::Sym("}")),
            '[' => out.push(Tok::Sym("[")),
            ']' => out.push(Tok::Sym("]")),
            '=' => out.push(Tok::Sym("=")),
            ';' => out.push(Tok::Sym(";")),
            ',' => out.push(Tok::Sym(",")),
            c if c.is_alphanumeric() || c == '_' => {
                let mut s = String::from(c);
                while let Some(&d) = cs.peek() {
                    if d.is_alphanumeric() || d == '_' || d == '.' {
                        s.push(d);
                        cs.next();
                    } else {
                        break;
                    }
                }
                out.push(Tok::Id(s));
            }
            c => panic!("unexpected character {c:?} in the DOT"),
        }
    }
    out
}

/// The parsed graph: its name, its nodes (declared or on an edge), its edges.
struct Digraph {
    name: String,
    nodes: Vec<String>,
    edges: Vec<(String, String)>,
}

/// A recursive-descent parser of DOT's grammar (graph, statement lists, subgraph braces, node,
/// edge and attribute statements, attribute lists); panics on anything else.
fn parse(dot: &str) -> Digraph {
    let t = tokens(dot);
    let mut i = 0;
    let id = |i: &mut usize| -> String {
        match &t[*i] {
            Tok::Id(s) => {
                *i += 1;
                s.clone()
            }
            other => panic!("expected an ID at token {i}, got {other:?}"),
        }
    };
    let sym = |i: &mut usize, s: &str| {
        assert_eq!(
            t[*i],
            Tok::Sym(match s {
                "{" => "{",
                "}" => "}",
                "[" => "[",
                "]" => "]",
                "=" => "=",
                ";" => ";",
                _ => "->",
            }),
            "at token {i}"
        );
        *i += 1;
    };
    assert_eq!(id(&mut i), "digraph");
    let name = id(&mut i);
    let mut g = Digraph {
        name,
        nodes: Vec::new(),
        edges: Vec::new(),
    };
    fn attrs(t: &[Tok], i: &mut usize) {
        if t[*i] == Tok::Sym("[") {
            *i += 1;
            while t[*i] != Tok::Sym("]") {
                assert!(matches!(t[*i], Tok::Id(_)), "attribute name at {i}");
                assert_eq!(t[*i + 1], Tok::Sym("="));
                assert!(matches!(t[*i + 2], Tok::Id(_)), "attribute value at {i}");
                *i += 3;
                if t[*i] == Tok::Sym(",") || t[*i] == Tok::Sym(";") {
                    *i += 1;
                }
            }
            *i += 1;
        }
    }
    sym(&mut i, "{");
    let mut depth = 1;
    while depth > 0 {
        match &t[i] {
            Tok::Sym("{") => {
                depth += 1;
                i += 1;
            }
            Tok::Sym("}") => {
                depth -= 1;
                i += 1;
            }
            Tok::Id(_) => {
                let a = id(&mut i);
                if t[i] == Tok::Sym("=") {
                    i += 1;
                    id(&mut i);
                } else if t[i] == Tok::Sym("->") {
                    i += 1;
                    let b = id(&mut i);
                    attrs(&t, &mut i);
                    for n in [&a, &b] {
                        if !g.nodes.contains(n) {
                            g.nodes.push(n.clone());
                        }
                    }
                    g.edges.push((a, b));
                } else {
                    attrs(&t, &mut i);
                    if !g.nodes.contains(&a) {
                        g.nodes.push(a);
                    }
                }
                sym(&mut i, ";");
            }
            other => panic!("unexpected {other:?} at token {i}"),
        }
    }
    assert_eq!(i, t.len(), "nothing after the graph");
    g
}

#[test]
fn graph_prints_dot_with_the_circuits_vertices() {
    for name in ["two-m-theta", "align", "two-m-communicating"] {
        let o = mobot(&["graph", name]);
        assert!(o.status.success(), "{name}: {o:?}");
        let g = parse(&stdout(&o));
        let want = CircuitGraph::by_name(name).unwrap();
        assert_eq!(g.name, name);
        let mut got = g.nodes.clone();
        got.sort();
        let mut expected: Vec<String> = want.vertices.iter().map(|v| v.name.to_string()).collect();
        expected.sort();
        assert_eq!(got, expected, "{name}: the vertices");
        assert_eq!(g.edges.len(), want.edges.len(), "{name}: the edges");
    }
    // Figure 3's data path: the bumpers feed measure-θ.
    let g = parse(&stdout(&mobot(&["graph", "two-m-theta"])));
    assert!(g.edges.contains(&("bumpers".into(), "measure-θ".into())));
}

#[test]
fn graph_writes_well_formed_svg_and_dot_files() {
    let dir = scratch("files");
    let (dot, svg) = (dir.join("g.dot"), dir.join("g.svg"));
    let o = mobot(&[
        "graph",
        "pusher-steerer",
        "--dot",
        dot.to_str().unwrap(),
        "--svg",
        svg.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{o:?}");
    assert!(o.stdout.is_empty(), "no DOT on stdout when writing files");
    parse(&std::fs::read_to_string(&dot).unwrap());
    let text = std::fs::read_to_string(&svg).unwrap();
    let doc = roxmltree::Document::parse(&text).expect("well-formed XML");
    assert_eq!(doc.root_element().tag_name().name(), "svg");
    let texts: Vec<&str> = doc
        .descendants()
        .filter(|n| n.has_tag_name("text"))
        .filter_map(|n| n.text())
        .collect();
    let g = CircuitGraph::by_name("pusher-steerer").unwrap();
    for v in g.vertices {
        assert!(texts.contains(&v.name), "the SVG names {:?}", v.name);
    }
    for e in g.edges {
        assert!(texts.contains(&e.label), "the SVG labels {:?}", e.label);
    }
}

#[test]
fn an_unknown_circuit_is_bad_input_naming_the_valid_ones() {
    for args in [&["graph", "sprr"][..], &["resources", "sprr"][..]] {
        let o = mobot(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains("sprr"), "{err}");
        for name in CircuitGraph::names() {
            assert!(err.contains(name), "{args:?} names {name}: {err}");
        }
    }
}

#[test]
fn resources_json_has_a_row_per_circuit_and_only_the_variant_communicates() {
    let o = mobot(&["resources", "--json"]);
    assert!(o.status.success(), "{o:?}");
    let v: Value = serde_json::from_str(&stdout(&o)).unwrap();
    let rows = v["circuits"].as_array().unwrap();
    let names: Vec<&str> = rows
        .iter()
        .map(|r| r["circuit"].as_str().unwrap())
        .collect();
    assert_eq!(names, CircuitGraph::names().collect::<Vec<_>>());
    for r in rows {
        let name = r["circuit"].as_str().unwrap();
        let bits = r["bits"].as_u64().unwrap();
        if name == "two-m-communicating" {
            assert!(bits > 0, "{name} communicates");
        } else {
            assert_eq!(bits, 0, "{name} has no link");
        }
        assert!(r["state_bytes"].as_u64().unwrap() > 0, "{name}");
        assert!(
            r["calls_per_tick"]["mean"].as_f64().unwrap() > 0.0,
            "{name}"
        );
        // The measured sensors are the graph's.
        let g = CircuitGraph::by_name(name).unwrap();
        let sensors: Vec<&str> = r["sensors"]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| s.as_str().unwrap())
            .collect();
        let mut declared: Vec<&str> = g
            .vertices
            .iter()
            .filter(|v| v.kind == VertexKind::Sensor)
            .map(|v| v.name)
            .collect();
        let mut measured = sensors.clone();
        declared.sort();
        measured.sort();
        assert_eq!(measured, declared, "{name}: sensors");
    }
}
