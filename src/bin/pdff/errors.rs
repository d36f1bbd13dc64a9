//! The library's messages in the command line's words: a parameter the
//! library names (`` `max_mesh_bytes` ``, see [`pdff::error`]) is printed
//! as its flag (`--max-mesh-bytes`). Every error and note pdff prints from
//! the library goes through [`render`].

use std::collections::HashSet;
use std::fmt::Display;
use std::sync::OnceLock;

use clap::CommandFactory;

/// Every long flag of every command, without its dashes (`max-mesh-bytes`).
fn long_flags() -> &'static HashSet<String> {
    static FLAGS: OnceLock<HashSet<String>> = OnceLock::new();
    FLAGS.get_or_init(|| {
        fn collect(command: &clap::Command, flags: &mut HashSet<String>) {
            flags.extend(
                command
                    .get_arguments()
                    .filter_map(|a| a.get_long())
                    .map(String::from),
            );
            for sub in command.get_subcommands() {
                collect(sub, flags);
            }
        }
        let mut flags = HashSet::new();
        collect(&crate::Cli::command(), &mut flags);
        flags
    })
}

/// Which family command runs, if one does: `pdff sweep` and `pdff map`
/// give the library's `ratios` (and the map's `joints`) as several flags.
static FAMILY: OnceLock<bool> = OnceLock::new();

/// Spell `ratios` as `--from/--to/--steps` and, for the map (`map`), the
/// family's `joints` as `--min-joints/--max-joints`: the flags of `pdff
/// sweep` and `pdff map`. Called once, before the command runs.
pub(crate) fn spell_family_flags(map: bool) {
    let _ = FAMILY.set(map);
}

/// The flag of the library's parameter `name` (`lock` → `--lock`,
/// `max_mesh_bytes` → `--max-mesh-bytes`, `map` → `--no-map`), if pdff has
/// one.
pub(crate) fn flag(name: &str) -> Option<String> {
    let family = FAMILY.get().copied();
    let special = match name {
        "ratios" if family.is_some() => Some("--from/--to/--steps".to_string()),
        "joints" if family == Some(true) => Some("--min-joints/--max-joints".to_string()),
        // The parts of a study that are on unless a flag turns them off.
        "ablation" | "sweep" | "map" | "timings" => Some(format!("--no-{name}")),
        "obstacle_file" => Some("--obstacles".to_string()),
        "obstacles" => Some("--obstacle".to_string()),
        "kinematics" => Some("--fk".to_string()),
        "switches" => Some("the switches (--basis-form, --comfort, ...)".to_string()),
        _ => None,
    };
    if special.is_some() {
        return special;
    }
    let long = name.replace('_', "-");
    long_flags().contains(&long).then(|| format!("--{long}"))
}

/// A message of the library with its parameters spelled as flags; a
/// parameter without a flag stays as the library wrote it.
pub(crate) fn render(message: impl Display) -> String {
    pdff::error::spell_parameters(&message.to_string(), flag)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parameters_become_flags_and_others_stay() {
        assert_eq!(flag("lock").as_deref(), Some("--lock"));
        assert_eq!(flag("max_mesh_bytes").as_deref(), Some("--max-mesh-bytes"));
        assert_eq!(flag("no_such_option"), None);
        assert_eq!(flag("map").as_deref(), Some("--no-map"));
        assert_eq!(flag("obstacle_file").as_deref(), Some("--obstacles"));
        assert_eq!(
            render("raise `max_urdf_bytes`, not `no_such_option`, nor `make all`"),
            "raise --max-urdf-bytes, not `no_such_option`, nor `make all`"
        );
        // Only the library's parameters: another crate's backticks stay.
        assert!(flag("name").is_some());
        assert_eq!(render("missing field `name`"), "missing field `name`");
    }
}
