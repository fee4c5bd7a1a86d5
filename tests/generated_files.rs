//! The committed descriptions (`modelDescription/`: FMI 2.0 at the top, FMI 3.0 under
//! `fmi3/`, with its `terminalsAndIcons.xml`) and headers (`include/wheelset_hunting.h`,
//! `include/wheelset_hunting_fmi3.h`) are what the code generates now, and the exported
//! functions have the standard's signatures (FMI 3.0: tests/python/test_fmi3.py compiles the
//! header against the standard's `fmi3Functions.h`).
//! `UPDATE_GENERATED=1 cargo test --test generated_files` rewrites the files.

use std::path::{Path, PathBuf};
use std::process::Command;

use wheelset_hunting::fmi2::model_description::model_description;
use wheelset_hunting::fmi2::{bogie, frame, wheelset};

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// `(name, valueReference)` of every variable of a model description (FMI 2.0's
/// `ScalarVariable`, FMI 3.0's typed elements).
fn references(xml: &str) -> Vec<(String, u32)> {
    use quick_xml::events::Event;
    let mut reader = quick_xml::Reader::from_str(xml);
    let (mut found, mut in_variables) = (Vec::new(), false);
    loop {
        match reader.read_event().unwrap() {
            Event::Start(e) if e.name().as_ref() == b"ModelVariables" => in_variables = true,
            Event::End(e) if e.name().as_ref() == b"ModelVariables" => in_variables = false,
            Event::Start(e) | Event::Empty(e) if in_variables => {
                let attribute = |key: &[u8]| {
                    e.try_get_attribute(key)
                        .unwrap()
                        .map(|a| String::from_utf8(a.value.to_vec()).unwrap())
                };
                if let (Some(name), Some(vr)) = (attribute(b"name"), attribute(b"valueReference")) {
                    found.push((name, vr.parse().unwrap()));
                }
            }
            Event::Eof => return found,
            _ => {}
        }
    }
}

/// The value references are the FMU's interface: a master's saved connections name them.
/// A variable that stays keeps its reference, and no reference passes to another variable;
/// this holds even when `UPDATE_GENERATED` rewrites the committed description.
fn assert_references_kept(committed: &str, generated: &str) {
    let (old, new) = (references(committed), references(generated));
    assert!(!old.is_empty() && !new.is_empty());
    for (name, vr) in &old {
        for (new_name, new_vr) in &new {
            assert!(
                (name == new_name) == (vr == new_vr),
                "{name} had value reference {vr}; now {new_name} has {new_vr}"
            );
        }
    }
}

fn check_current(path: &Path, generated: &str) {
    if path
        .file_name()
        .is_some_and(|n| n == "modelDescription.xml")
    {
        if let Ok(committed) = std::fs::read_to_string(path) {
            assert_references_kept(&committed, generated);
        }
    }
    if std::env::var_os("UPDATE_GENERATED").is_some() {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(path, generated).unwrap();
    }
    let committed = std::fs::read_to_string(path).unwrap_or_default();
    assert!(
        committed == generated,
        "{} is out of date: run UPDATE_GENERATED=1 cargo test --test generated_files",
        path.display()
    );
}

#[test]
fn a_changed_value_reference_is_caught() {
    let committed =
        std::fs::read_to_string(repo().join("modelDescription/modelDescription.xml")).unwrap();
    assert_references_kept(&committed, &committed);
    let moved = committed.replace("valueReference=\"7\"", "valueReference=\"99\"");
    assert!(std::panic::catch_unwind(|| assert_references_kept(&committed, &moved)).is_err());
}

#[test]
fn model_descriptions_are_current() {
    check_current(
        &repo().join("modelDescription/modelDescription.xml"),
        &model_description::<wheelset::Values>(),
    );
    check_current(
        &repo().join("modelDescription/BogieFrame/modelDescription.xml"),
        &model_description::<frame::Values>(),
    );
    check_current(
        &repo().join("modelDescription/BogieHunting/modelDescription.xml"),
        &model_description::<bogie::Values>(),
    );
}

#[test]
fn fmi3_descriptions_and_terminals_are_current() {
    use wheelset_hunting::fmi3::model_description::{model_description, terminals_and_icons};
    let dir = repo().join("modelDescription/fmi3");
    check_current(
        &dir.join("modelDescription.xml"),
        &model_description::<wheelset::Values>(),
    );
    check_current(
        &dir.join("terminalsAndIcons.xml"),
        &terminals_and_icons::<wheelset::Values>(),
    );
    check_current(
        &dir.join("BogieFrame/modelDescription.xml"),
        &model_description::<frame::Values>(),
    );
    check_current(
        &dir.join("BogieFrame/terminalsAndIcons.xml"),
        &terminals_and_icons::<frame::Values>(),
    );
    check_current(
        &dir.join("BogieHunting/modelDescription.xml"),
        &model_description::<bogie::Values>(),
    );
}

/// The same value references in both editions: a master's connections carry over.
#[test]
fn both_editions_share_the_value_references() {
    use wheelset_hunting::fmi3::model_description::model_description as fmi3;
    for (two, three) in [
        (
            model_description::<wheelset::Values>(),
            fmi3::<wheelset::Values>(),
        ),
        (
            model_description::<frame::Values>(),
            fmi3::<frame::Values>(),
        ),
        (
            model_description::<bogie::Values>(),
            fmi3::<bogie::Values>(),
        ),
    ] {
        let mut in_three = references(&three);
        assert_eq!(
            in_three.remove(0).0,
            "time",
            "FMI 3.0 adds the independent variable"
        );
        assert_eq!(references(&two), in_three);
    }
}

fn header() -> String {
    let config = cbindgen::Config {
        language: cbindgen::Language::C,
        include_guard: Some("WHEELSET_HUNTING_H".into()),
        header: Some(
            "/* FMI 2.0 API (common, Co-Simulation, Model Exchange) of the WheelsetHunting and */\n\
             /* BogieFrame FMUs, exported by src/fmi2/exports.rs. */\n\
             /* Generated by cbindgen from src/fmi2 (tests/generated_files.rs): do not edit. */"
                .into(),
        ),
        usize_is_size_t: true,
        no_includes: true,
        sys_includes: vec!["stddef.h".into()],
        cpp_compat: true,
        ..Default::default()
    };
    let mut out = Vec::new();
    cbindgen::Builder::new()
        .with_config(config)
        // Only the FMI types and entry points: the rest of the crate is not C API.
        .with_src(repo().join("src/fmi2/types.rs"))
        .with_src(repo().join("src/fmi2/exports.rs"))
        .generate()
        .expect("cbindgen parses the crate")
        .write(&mut out);
    String::from_utf8(out).unwrap()
}

#[test]
fn header_is_current() {
    check_current(&repo().join("include/wheelset_hunting.h"), &header());
}

/// The FMI 3.0 functions, declared with the standard's types from `fmi3FunctionTypes.h` (which
/// a master has), so that a compiler checks each against `fmi3Functions.h`.
fn fmi3_header() -> String {
    let types = std::fs::read_to_string(repo().join("src/fmi3/types.rs")).unwrap();
    let standard_types: Vec<String> = types
        .lines()
        .filter_map(|line| {
            let rest = line
                .strip_prefix("pub type ")
                .or_else(|| line.strip_prefix("pub enum "))
                .or_else(|| line.strip_prefix("pub const "))?;
            Some(rest.split([' ', '=', ':']).next()?.to_string())
        })
        .collect();
    assert!(standard_types.iter().any(|t| t == "fmi3Status"));
    let mut config = cbindgen::Config {
        language: cbindgen::Language::C,
        include_guard: Some("WHEELSET_HUNTING_FMI3_H".into()),
        header: Some(
            "/* FMI 3.0 API (common, Co-Simulation, Model Exchange, Scheduled Execution) of */\n\
             /* the WheelsetHunting and BogieFrame FMUs, exported by src/fmi3/exports.rs. */\n\
             /* Generated by cbindgen from src/fmi3 (tests/generated_files.rs): do not edit. */"
                .into(),
        ),
        usize_is_size_t: true,
        no_includes: true,
        sys_includes: vec!["stddef.h".into()],
        includes: vec!["fmi3FunctionTypes.h".into()],
        cpp_compat: true,
        ..Default::default()
    };
    config.export.exclude = standard_types;
    let mut out = Vec::new();
    cbindgen::Builder::new()
        .with_config(config)
        .with_src(repo().join("src/fmi3/types.rs"))
        .with_src(repo().join("src/fmi3/exports.rs"))
        .generate()
        .expect("cbindgen parses the crate")
        .write(&mut out);
    String::from_utf8(out).unwrap()
}

#[test]
fn fmi3_header_is_current() {
    let header = fmi3_header();
    assert!(!header.contains("typedef"), "no type of our own: {header}");
    // The 75 functions of fmi3Functions.h but the three instantiations, fmi3GetVersion and
    // fmi3FreeInstance return a status.
    assert_eq!(header.matches("fmi3Status fmi3").count(), 70);
    check_current(&repo().join("include/wheelset_hunting_fmi3.h"), &header);
}

#[test]
fn exported_functions_have_the_standard_signatures() {
    // tests/c/signatures.c spells out the standard's function types and asserts at compile
    // time that each declaration of our header is compatible with it.
    let output = Command::new("cc")
        .args(["-std=c11", "-Wall", "-Werror", "-fsyntax-only", "-I"])
        .arg(repo().join("include"))
        .arg(repo().join("tests/c/signatures.c"))
        .output()
        .expect("a C compiler (cc) is installed");
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
}
