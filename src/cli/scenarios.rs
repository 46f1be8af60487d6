//! `mobot scenarios`: the built-ins, one line each.

use mobot_sim::builtin::builtins;

use super::Failure;

/// Prints every built-in scenario's name and description.
pub fn list() -> Result<(), Failure> {
    let width = builtins().iter().map(|b| b.name.len()).max().unwrap_or(0);
    for b in builtins() {
        println!("{:width$}  {}", b.name, b.description);
    }
    Ok(())
}
