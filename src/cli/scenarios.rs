//! `mobot scenarios`: the built-ins, one line each.

use mobot_sim::builtin::builtins;

use super::Failure;
use super::out::say;

/// Prints every built-in scenario's name and description.
pub fn list() -> Result<(), Failure> {
    let width = builtins().iter().map(|b| b.name.len()).max().unwrap_or(0);
    for b in builtins() {
        say!("{:width$}  {}", b.name, b.description);
    }
    Ok(())
}
