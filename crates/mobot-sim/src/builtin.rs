//! The built-in scenarios: scenario files shipped inside the crate (`scenarios/NAME.toml`), run
//! by name (`mobot run push-straight`, `World.scenario("push-straight")`). Each is an ordinary
//! scenario file with a goal; the list holds only scenarios whose programs exist and reach that
//! goal.

/// One built-in scenario.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Builtin {
    /// Its name (also the file's `name`).
    pub name: &'static str,
    /// What it shows (the file's `description`).
    pub description: &'static str,
    /// The scenario file's text.
    pub toml: &'static str,
}

static BUILTINS: &[Builtin] = &[
    Builtin {
        name: "align",
        description: "TOMMY squares up to a crate's face from 30 degrees off (Figure 8), then pushes it straight",
        toml: include_str!("../scenarios/align.toml"),
    },
    Builtin {
        name: "push-straight",
        description: "Two TOMMYs push a box 3 m in a straight line with Protocol 2M-theta, no communication",
        toml: include_str!("../scenarios/push-straight.toml"),
    },
    Builtin {
        name: "couch-reorient",
        description: "Two robots reorient a couch three full turns with ASYNC-ONLINE, no communication",
        toml: include_str!("../scenarios/couch-reorient.toml"),
    },
    Builtin {
        name: "reorient-team",
        description: "Three robots running the same ASYNC-ONLINE program, unchanged, turn the couch three times",
        toml: include_str!("../scenarios/reorient-team.toml"),
    },
    Builtin {
        name: "pusher-steerer-arc",
        description: "A Pusher and a Steerer guide a box round a 2.5 m-radius, 90-degree arc; only the Steerer knows the path",
        toml: include_str!("../scenarios/pusher-steerer-arc.toml"),
    },
    Builtin {
        name: "pusher-steerer-path",
        description: "A Pusher and a Steerer guide a box 15.24 m (fifty feet) along a curving path",
        toml: include_str!("../scenarios/pusher-steerer-path.toml"),
    },
    Builtin {
        name: "back-and-fill",
        description: "A Pusher and a Steerer reverse the box by trading roles (back-and-fill), turning it 90 degrees",
        toml: include_str!("../scenarios/back-and-fill.toml"),
    },
];

/// Every built-in scenario, in a fixed order.
pub fn builtins() -> &'static [Builtin] {
    BUILTINS
}

/// The built-in scenario called `name`.
pub fn builtin(name: &str) -> Option<&'static Builtin> {
    BUILTINS.iter().find(|b| b.name == name)
}

/// The built-in names, comma-separated (for "no such scenario" messages).
pub fn names() -> String {
    BUILTINS
        .iter()
        .map(|b| b.name)
        .collect::<Vec<_>>()
        .join(", ")
}
