//! The graphs are the circuits: each circuit runs in its resource-accounting scene on a counting
//! bus, and the bus capabilities it really called (sensors read, actuators driven, link ends
//! used) are exactly the sensor and actuator vertices of its graph; only the communicating
//! variant sends bits.

use mobot_circuits::graph::{CircuitGraph, VertexKind};
use mobot_supermodularity::resources::{measure_all, names, table};

#[test]
fn every_graph_has_exactly_the_capabilities_its_circuit_uses() {
    let rows = measure_all(1);
    print!("{}", table(&rows));
    assert_eq!(rows.len(), CircuitGraph::all().len());
    let mut wrong = Vec::new();
    for r in &rows {
        let g = CircuitGraph::by_name(r.circuit).unwrap();
        let declared = g.capabilities();
        for (what, measured, kind) in [
            ("sensors read", r.sensors, VertexKind::Sensor),
            ("actuators driven", r.actuators, VertexKind::Actuator),
        ] {
            let drawn = declared.of_kind(kind);
            if measured != drawn {
                wrong.push(format!(
                    "{}: {what} [{}], the graph's {kind:?} vertices [{}]",
                    r.circuit,
                    names(measured),
                    names(drawn)
                ));
            }
        }
        assert!(r.ticks > 0, "{} ran", r.circuit);
        if r.circuit == "two-m-communicating" {
            assert!(r.bits > 0, "the variant communicates");
        } else {
            assert_eq!(r.bits, 0, "{} has no link", r.circuit);
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}
