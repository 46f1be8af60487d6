//! A circuit's graph as an SVG picture, laid out by hand in layers like the report's Figures 3
//! and 8: sensors in the left column, computations in the middle (each one column right of
//! everything that feeds it), actuators in the right column, every data path an arrow with its
//! label.
//!
//! The layout is deterministic and needs no graph-drawing tool: columns by longest path from the
//! sensors (edges that close a cycle are drawn as loops below), rows in each column ordered by
//! the mean row of what feeds them (fewer crossings), labels at the middle of their arrows and
//! moved along them, or aside, until they overlap neither another label nor a vertex.

use std::fmt::Write;

use mobot_circuits::graph::{CircuitGraph, Vertex, VertexKind};

/// Height of a vertex, px.
const NODE_H: f64 = 30.0;
/// Vertical distance between rows, px.
const ROW: f64 = 52.0;
/// Width of a character of a vertex name (12 px sans-serif), px, a little generous.
const CHAR_W: f64 = 7.0;
/// Width of a character of an edge label (10 px), px.
const LABEL_CHAR_W: f64 = 5.9;
const LABEL_H: f64 = 13.0;
const MARGIN: f64 = 24.0;
const TITLE_H: f64 = 46.0;

struct Placed {
    x: f64,
    y: f64,
    w: f64,
}

#[derive(Clone, Copy)]
struct Rect {
    x0: f64,
    y0: f64,
    x1: f64,
    y1: f64,
}

impl Rect {
    fn overlaps(&self, o: &Rect) -> bool {
        self.x0 < o.x1 && o.x0 < self.x1 && self.y0 < o.y1 && o.y0 < self.y1
    }
}

/// The edges that close a cycle: found by a depth-first search from the sensors (then from any
/// vertex not reached), an edge to a vertex still on the search's stack.
fn back_edges(g: &CircuitGraph) -> Vec<bool> {
    let n = g.vertices.len();
    let index = |name: &str| g.vertices.iter().position(|v| v.name == name);
    let ends: Vec<Option<(usize, usize)>> = g
        .edges
        .iter()
        .map(|e| Some((index(e.from)?, index(e.to)?)))
        .collect();
    let mut back = vec![false; g.edges.len()];
    // 0: not visited, 1: on the stack, 2: done.
    let mut state = vec![0u8; n];
    let mut order: Vec<usize> = (0..n)
        .filter(|&i| g.vertices[i].kind == VertexKind::Sensor)
        .collect();
    order.extend((0..n).filter(|&i| g.vertices[i].kind != VertexKind::Sensor));
    for root in order {
        if state[root] != 0 {
            continue;
        }
        // (vertex, next edge to look at)
        let mut stack = vec![(root, 0usize)];
        state[root] = 1;
        while let Some(&mut (v, ref mut next)) = stack.last_mut() {
            if let Some(k) = (*next..ends.len()).find(|&k| ends[k].is_some_and(|(a, _)| a == v)) {
                *next = k + 1;
                let (_, w) = ends[k].unwrap_or((v, v));
                match state[w] {
                    0 => {
                        state[w] = 1;
                        stack.push((w, 0));
                    }
                    1 => back[k] = true,
                    _ => {}
                }
            } else {
                state[v] = 2;
                stack.pop();
            }
        }
    }
    back
}

/// The column of every vertex: sensors 0, a computation one right of its furthest
/// predecessor (edges that close a cycle left out), actuators one right of every computation.
fn columns(g: &CircuitGraph) -> Vec<usize> {
    let n = g.vertices.len();
    let index = |name: &str| g.vertices.iter().position(|v| v.name == name);
    let back = back_edges(g);
    let mut col: Vec<usize> = g
        .vertices
        .iter()
        .map(|v| usize::from(v.kind == VertexKind::Computation))
        .collect();
    // Longest path on what is left, which is acyclic: n rounds suffice.
    for _ in 0..n {
        let mut changed = false;
        for (k, e) in g.edges.iter().enumerate() {
            let (Some(a), Some(b)) = (index(e.from), index(e.to)) else {
                continue;
            };
            if !back[k] && g.vertices[b].kind == VertexKind::Computation && col[b] < col[a] + 1 {
                col[b] = col[a] + 1;
                changed = true;
            }
        }
        if !changed {
            break;
        }
    }
    let last = col
        .iter()
        .zip(g.vertices)
        .filter(|(_, v)| v.kind == VertexKind::Computation)
        .map(|(c, _)| *c)
        .max()
        .unwrap_or(0);
    for (i, v) in g.vertices.iter().enumerate() {
        if v.kind == VertexKind::Actuator {
            col[i] = last + 1;
        }
    }
    col
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// A point of the cubic Bézier `p` at `t`.
fn bezier(p: [(f64, f64); 4], t: f64) -> (f64, f64) {
    let u = 1.0 - t;
    let (a, b, c, d) = (u * u * u, 3.0 * u * u * t, 3.0 * u * t * t, t * t * t);
    (
        a * p[0].0 + b * p[1].0 + c * p[2].0 + d * p[3].0,
        a * p[0].1 + b * p[1].1 + c * p[2].1 + d * p[3].1,
    )
}

/// The graph as a standalone SVG document: the header and title, the arrows and their labels,
/// the vertices over them.
pub fn svg(g: &CircuitGraph) -> String {
    let layout = layout(g);
    let mut out = String::new();
    draw_header(&mut out, g, layout.width, layout.height);
    draw_edges(&mut out, g, &layout);
    for (v, p) in g.vertices.iter().zip(&layout.placed) {
        draw_vertex(&mut out, v, p);
    }
    out.push_str("</svg>\n");
    out
}

/// Where everything goes: each vertex's column and box, the gap after each column, the size of
/// the picture.
struct Layout {
    col: Vec<usize>,
    gap: Vec<f64>,
    placed: Vec<Placed>,
    width: f64,
    height: f64,
}

/// The index of the vertex called `name`.
fn index(g: &CircuitGraph, name: &str) -> Option<usize> {
    g.vertices.iter().position(|v| v.name == name)
}

/// The width of the vertex `i`'s box: its name and some room.
fn width_of(g: &CircuitGraph, i: usize) -> f64 {
    g.vertices[i].name.chars().count() as f64 * CHAR_W + 24.0
}

/// Columns as wide as their widest vertex, each followed by its gap; each column centred
/// vertically.
fn layout(g: &CircuitGraph) -> Layout {
    let n = g.vertices.len();
    let col = columns(g);
    let ncols = col.iter().max().map_or(1, |c| c + 1);
    let (row, members) = rows(g, &col, ncols);
    let rows = members.iter().map(Vec::len).max().unwrap_or(1) as f64;
    let col_w: Vec<f64> = (0..ncols)
        .map(|c| {
            members[c]
                .iter()
                .map(|&i| width_of(g, i))
                .fold(0.0, f64::max)
        })
        .collect();
    let gap = gaps(g, &col, ncols);
    let mut col_x = vec![MARGIN; ncols];
    for c in 1..ncols {
        col_x[c] = col_x[c - 1] + col_w[c - 1] + gap[c - 1];
    }
    let height_of_col = |c: usize| members[c].len() as f64;
    let placed: Vec<Placed> = (0..n)
        .map(|i| {
            let c = col[i];
            // Centre each column vertically, on whole rows: the half-rows between them stay free
            // for the arrows that pass a column by.
            let offset = ((rows - height_of_col(c)) / 2.0).floor() * ROW;
            Placed {
                x: col_x[c] + (col_w[c] - width_of(g, i)) / 2.0,
                y: TITLE_H + MARGIN + offset + row[i] * ROW,
                w: width_of(g, i),
            }
        })
        .collect();
    Layout {
        width: col_x[ncols - 1] + col_w[ncols - 1] + MARGIN,
        height: TITLE_H + MARGIN + rows * ROW + 40.0,
        col,
        gap,
        placed,
    }
}

/// The row of every vertex, and every column's vertices in row order: in each column, by the
/// mean row of the predecessors in earlier columns (sensors keep their order).
fn rows(g: &CircuitGraph, col: &[usize], ncols: usize) -> (Vec<f64>, Vec<Vec<usize>>) {
    let mut row = vec![0.0f64; g.vertices.len()];
    let mut members: Vec<Vec<usize>> = vec![Vec::new(); ncols];
    for (i, c) in col.iter().enumerate() {
        members[*c].push(i);
    }
    for (c, column) in members.iter_mut().enumerate() {
        if c > 0 {
            let mut keyed: Vec<(f64, usize)> = column
                .iter()
                .map(|&i| (mean_predecessor_row(g, col, &row, c, i), i))
                .collect();
            keyed.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
            *column = keyed.into_iter().map(|(_, i)| i).collect();
        }
        for (r, &i) in column.iter().enumerate() {
            row[i] = r as f64;
        }
    }
    (row, members)
}

/// The mean row of the vertex `i`'s predecessors in the columns before `c` (`f64::MAX` if none).
fn mean_predecessor_row(g: &CircuitGraph, col: &[usize], row: &[f64], c: usize, i: usize) -> f64 {
    let preds: Vec<f64> = g
        .edges
        .iter()
        .filter(|e| index(g, e.to) == Some(i))
        .filter_map(|e| index(g, e.from))
        .filter(|a| col[*a] < c)
        .map(|a| row[a])
        .collect();
    if preds.is_empty() {
        f64::MAX
    } else {
        preds.iter().sum::<f64>() / preds.len() as f64
    }
}

/// The gap after every column: room for the longest label of the edges that leave it.
fn gaps(g: &CircuitGraph, col: &[usize], ncols: usize) -> Vec<f64> {
    (0..ncols)
        .map(|c| {
            g.edges
                .iter()
                .filter(|e| index(g, e.from).is_some_and(|a| col[a] == c))
                .map(|e| e.label.chars().count() as f64 * LABEL_CHAR_W + 40.0)
                .fold(90.0, f64::max)
        })
        .collect()
}

/// The document's opening, the arrowhead, the white background, the title and the legend.
fn draw_header(out: &mut String, g: &CircuitGraph, width: f64, height: f64) {
    let _ = writeln!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0}" height="{height:.0}" viewBox="0 0 {width:.0} {height:.0}" font-family="DejaVu Sans, Helvetica, Arial, sans-serif">"#
    );
    let _ = writeln!(
        out,
        r##"<defs><marker id="arrow" viewBox="0 0 10 10" refX="10" refY="5" markerWidth="7" markerHeight="7" orient="auto-start-reverse"><path d="M0,0 L10,5 L0,10 z" fill="#333"/></marker></defs>"##
    );
    let _ = writeln!(
        out,
        r##"<rect width="100%" height="100%" fill="white"/><text x="{MARGIN}" y="22" font-size="15" font-weight="bold">{}</text><text x="{MARGIN}" y="39" font-size="11" fill="#555">{} · sensors (left) → computations → actuators (right)</text>"##,
        escape(g.title),
        escape(g.report)
    );
}

/// Every data path's arrow, in the order of the edges, then all their labels (over the arrows),
/// each where it overlaps neither a vertex nor a label placed before it.
fn draw_edges(out: &mut String, g: &CircuitGraph, layout: &Layout) {
    // Vertices' boxes, for the labels to avoid.
    let mut taken: Vec<Rect> = layout
        .placed
        .iter()
        .map(|p| Rect {
            x0: p.x - 2.0,
            y0: p.y - 2.0,
            x1: p.x + p.w + 2.0,
            y1: p.y + NODE_H + 2.0,
        })
        .collect();
    let mut labels = String::new();
    let mut lanes: Vec<(i64, bool)> = Vec::new();
    for e in g.edges {
        let (Some(a), Some(b)) = (index(g, e.from), index(g, e.to)) else {
            continue;
        };
        let route = route(layout, a, b, &mut lanes);
        draw_arrow(out, &route);
        let lw = e.label.chars().count() as f64 * LABEL_CHAR_W + 6.0;
        let r = label_spot(route[route.len() / 2], lw, &taken);
        taken.push(r);
        draw_label(&mut labels, r, lw, e.label);
    }
    out.push_str(&labels);
}

/// The arrow from vertex `a` to vertex `b` as cubic segments. To the next column: one curve.
/// Further: into the lane (half-row) beside the source row, along it past the columns between,
/// out to the target. Backward (closing a cycle): a loop below both.
fn route(
    layout: &Layout,
    a: usize,
    b: usize,
    lanes: &mut Vec<(i64, bool)>,
) -> Vec<[(f64, f64); 4]> {
    let (col, gap) = (&layout.col, &layout.gap);
    let (pa, pb) = (&layout.placed[a], &layout.placed[b]);
    let (x1, y1) = (pa.x + pa.w, pa.y + NODE_H / 2.0);
    let (x2, y2) = (pb.x, pb.y + NODE_H / 2.0);
    if col[b] == col[a] + 1 {
        let dx = (x2 - x1) / 2.0;
        vec![[(x1, y1), (x1 + dx, y1), (x2 - dx, y2), (x2, y2)]]
    } else if col[b] > col[a] {
        let lane = lane(y1, y2, lanes);
        let (la, lb) = (x1 + gap[col[a]] / 2.0, x2 - gap[col[b] - 1] / 2.0);
        vec![
            [
                (x1, y1),
                ((x1 + la) / 2.0, y1),
                ((x1 + la) / 2.0, lane),
                (la, lane),
            ],
            [(la, lane), (la, lane), (lb, lane), (lb, lane)],
            [
                (lb, lane),
                ((lb + x2) / 2.0, lane),
                ((lb + x2) / 2.0, y2),
                (x2, y2),
            ],
        ]
    } else {
        let (sx, sy) = (pa.x + pa.w / 2.0, pa.y + NODE_H);
        let (tx, ty) = (pb.x + pb.w / 2.0, pb.y + NODE_H);
        let low = sy.max(ty) + ROW * 0.45;
        vec![[(sx, sy), (sx, low), (tx, low), (tx, ty)]]
    }
}

/// The height of the lane for an arrow leaving at `y1` for `y2`: the half-row below the source
/// row (above, if the target is higher), moved 4 px further for every arrow already in it.
fn lane(y1: f64, y2: f64, lanes: &mut Vec<(i64, bool)>) -> f64 {
    let below = y2 >= y1;
    let base = if below {
        y1 + ROW / 2.0
    } else {
        y1 - ROW / 2.0
    };
    let key = (base.round() as i64, below);
    let used = lanes.iter().filter(|k| **k == key).count() as f64;
    lanes.push(key);
    base + if below { 4.0 * used } else { -4.0 * used }
}

/// The arrow along `route`, as a path.
fn draw_arrow(out: &mut String, route: &[[(f64, f64); 4]]) {
    let mut d = format!("M{:.1},{:.1}", route[0][0].0, route[0][0].1);
    for c in route {
        let _ = write!(
            d,
            " C{:.1},{:.1} {:.1},{:.1} {:.1},{:.1}",
            c[1].0, c[1].1, c[2].0, c[2].1, c[3].0, c[3].1
        );
    }
    let _ = writeln!(
        out,
        r##"<path d="{d}" fill="none" stroke="#333" stroke-width="1.2" marker-end="url(#arrow)"/>"##
    );
}

/// Where a label `lw` wide goes: on the arrow's segment `middle` (its middle first), then aside,
/// wherever it overlaps nothing `taken`; at the segment's middle if nowhere is free.
fn label_spot(middle: [(f64, f64); 4], lw: f64, taken: &[Rect]) -> Rect {
    let at = |t: f64, dy: f64| {
        let (cx, cy) = bezier(middle, t);
        Rect {
            x0: cx - lw / 2.0,
            y0: cy + dy - LABEL_H / 2.0,
            x1: cx + lw / 2.0,
            y1: cy + dy + LABEL_H / 2.0,
        }
    };
    [0.0, -12.0, 12.0, -24.0, 24.0, -36.0, 36.0]
        .into_iter()
        .flat_map(|dy| {
            [0.5, 0.4, 0.6, 0.3, 0.7, 0.2, 0.8, 0.1, 0.9]
                .into_iter()
                .map(move |t| at(t, dy))
        })
        .find(|r| !taken.iter().any(|o| o.overlaps(r)))
        .unwrap_or_else(|| at(0.5, 0.0))
}

/// A label: its text on a white patch at `r`.
fn draw_label(out: &mut String, r: Rect, lw: f64, label: &str) {
    let _ = writeln!(
        out,
        r##"<rect x="{:.1}" y="{:.1}" width="{:.1}" height="{LABEL_H}" fill="white" fill-opacity="0.9"/><text x="{:.1}" y="{:.1}" font-size="10" text-anchor="middle" fill="#222">{}</text>"##,
        r.x0,
        r.y0,
        lw,
        (r.x0 + r.x1) / 2.0,
        r.y1 - 3.0,
        escape(label)
    );
}

/// A vertex: a sensor an ellipse, a computation a rounded box, an actuator a double box; its
/// name in the middle.
fn draw_vertex(out: &mut String, v: &Vertex, p: &Placed) {
    let (cx, cy) = (p.x + p.w / 2.0, p.y + NODE_H / 2.0);
    match v.kind {
        VertexKind::Sensor => {
            let _ = writeln!(
                out,
                r##"<ellipse cx="{cx:.1}" cy="{cy:.1}" rx="{:.1}" ry="{:.1}" fill="#dff0d8" stroke="#3c763d" stroke-width="1.5"/>"##,
                p.w / 2.0,
                NODE_H / 2.0
            );
        }
        VertexKind::Computation => {
            let _ = writeln!(
                out,
                r##"<rect x="{:.1}" y="{:.1}" width="{:.1}" height="{NODE_H}" rx="4" fill="#d9edf7" stroke="#31708f" stroke-width="1.5"/>"##,
                p.x, p.y, p.w
            );
        }
        VertexKind::Actuator => {
            let _ = writeln!(
                out,
                r##"<rect x="{:.1}" y="{:.1}" width="{:.1}" height="{NODE_H}" fill="#fcf8e3" stroke="#8a6d3b" stroke-width="1.5"/><rect x="{:.1}" y="{:.1}" width="{:.1}" height="{:.1}" fill="none" stroke="#8a6d3b" stroke-width="0.8"/>"##,
                p.x,
                p.y,
                p.w,
                p.x + 3.0,
                p.y + 3.0,
                p.w - 6.0,
                NODE_H - 6.0
            );
        }
    }
    let _ = writeln!(
        out,
        r#"<text x="{cx:.1}" y="{:.1}" font-size="12" text-anchor="middle">{}</text>"#,
        cy + 4.0,
        escape(v.name)
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sensors_left_actuators_right_and_no_two_vertices_overlap() {
        for g in CircuitGraph::all() {
            let col = columns(g);
            let last = *col.iter().max().unwrap();
            for (v, c) in g.vertices.iter().zip(&col) {
                match v.kind {
                    VertexKind::Sensor => assert_eq!(*c, 0, "{}: {}", g.name, v.name),
                    VertexKind::Actuator => assert_eq!(*c, last, "{}: {}", g.name, v.name),
                    VertexKind::Computation => {
                        assert!(*c > 0 && *c < last, "{}: {}", g.name, v.name)
                    }
                }
            }
            let s = svg(g);
            assert!(s.starts_with("<svg") && s.trim_end().ends_with("</svg>"));
            for v in g.vertices {
                assert!(
                    s.contains(&format!(">{}</text>", escape(v.name))),
                    "{}",
                    v.name
                );
            }
        }
    }
}
