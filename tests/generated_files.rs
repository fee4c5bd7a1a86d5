//! The committed descriptions (`modelDescription/`: FMI 2.0 at the top, FMI 3.0 under
//! `fmi3/`, with its `terminalsAndIcons.xml`) and headers (`include/wheelset_hunting.h`,
//! `include/wheelset_hunting_fmi3.h`) are what the code generates now, and the exported
//! functions have the standard's signatures (FMI 3.0: tests/python/test_fmi3.py compiles the
//! header against the standard's `fmi3Functions.h`).
//! `UPDATE_GENERATED=1 cargo test --test generated_files` rewrites the files.

use std::path::{Path, PathBuf};
use std::process::Command;

use wheelset_hunting::fmi2::model_description::model_description;
use wheelset_hunting::fmus::{bogie, carbody, frame, vehicle, wheelset};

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

/// What is generated of each model: its folder below `modelDescription/` (and below
/// `modelDescription/fmi3/`), its FMI 2.0 and FMI 3.0 descriptions, and its FMI 3.0
/// `terminalsAndIcons.xml` where it has terminals.
struct Generated {
    folder: &'static str,
    fmi2: fn() -> String,
    fmi3: fn() -> String,
    terminals: Option<fn() -> String>,
}

fn generated() -> [Generated; 5] {
    use wheelset_hunting::fmi3::model_description::{
        model_description as fmi3, terminals_and_icons,
    };
    [
        Generated {
            folder: "",
            fmi2: model_description::<wheelset::Values>,
            fmi3: fmi3::<wheelset::Values>,
            terminals: Some(terminals_and_icons::<wheelset::Values>),
        },
        Generated {
            folder: "BogieFrame",
            fmi2: model_description::<frame::Values>,
            fmi3: fmi3::<frame::Values>,
            terminals: Some(terminals_and_icons::<frame::Values>),
        },
        Generated {
            folder: "BogieHunting",
            fmi2: model_description::<bogie::Values>,
            fmi3: fmi3::<bogie::Values>,
            terminals: None,
        },
        Generated {
            folder: "CarBody",
            fmi2: model_description::<carbody::Values>,
            fmi3: fmi3::<carbody::Values>,
            terminals: Some(terminals_and_icons::<carbody::Values>),
        },
        Generated {
            folder: "VehicleHunting",
            fmi2: model_description::<vehicle::Values>,
            fmi3: fmi3::<vehicle::Values>,
            terminals: None,
        },
    ]
}

#[test]
fn model_descriptions_are_current() {
    for model in generated() {
        let dir = repo().join("modelDescription").join(model.folder);
        check_current(&dir.join("modelDescription.xml"), &(model.fmi2)());
    }
}

#[test]
fn fmi3_descriptions_and_terminals_are_current() {
    for model in generated() {
        let dir = repo().join("modelDescription/fmi3").join(model.folder);
        check_current(&dir.join("modelDescription.xml"), &(model.fmi3)());
        if let Some(terminals) = model.terminals {
            check_current(&dir.join("terminalsAndIcons.xml"), &terminals());
        }
    }
}

/// The same value references in both editions: a master's connections carry over.
#[test]
fn both_editions_share_the_value_references() {
    for model in generated() {
        let mut in_three = references(&(model.fmi3)());
        assert_eq!(
            in_three.remove(0).0,
            "time",
            "FMI 3.0 adds the independent variable"
        );
        assert_eq!(references(&(model.fmi2)()), in_three);
    }
}

/// What the braces after `opening` in `text` hold.
fn invocation_body(text: &str, opening: &str) -> String {
    let start = text.find(opening).unwrap_or_else(|| panic!("no {opening}")) + opening.len();
    let mut depth = 1;
    for (i, c) in text[start..].char_indices() {
        depth += match c {
            '{' => 1,
            '}' => -1,
            _ => 0,
        };
        if depth == 0 {
            return text[start..start + i].to_string();
        }
    }
    panic!("unclosed {opening}")
}

/// An edition's `api.rs`, and the items of its main `entry_points!` block (after the block's
/// `$ export_...;` head: `export_fmi2`, `export_fmi3_functions`).
fn api_and_entry_point_items(edition: &str) -> (String, String) {
    let source = std::fs::read_to_string(repo().join("src").join(edition).join("api.rs")).unwrap();
    let opening = format!("crate::entry_points! {{ $ export_{edition}");
    let items = invocation_body(&source, &opening)
        .split_once(';')
        .unwrap()
        .1
        .to_string();
    (source, items)
}

/// The entry points of an edition as cbindgen reads them: the functions inside the
/// `entry_points!` blocks of its `api.rs` (where each is written once), marked `#[no_mangle]`
/// as its export macro marks them. `families` expands the one `macro_rules!` of rows there
/// (FMI 3.0's accessors of absent types, its clock functions): the macro's name, then its
/// template's placeholders in row order.
fn entry_points(edition: &str, families: &[(&str, &[&str])]) -> String {
    let (source, mut items) = api_and_entry_point_items(edition);
    for (family, placeholders) in families {
        let rule = invocation_body(&source, &format!("macro_rules! {family} {{"));
        let template = rule
            .split_once("; $(")
            .expect("the template repeats over the rows")
            .1
            .rsplit_once(")* }")
            .expect("the repetition closes")
            .0
            .to_string();
        let rows = invocation_body(&source, &format!("{family}! {{ $"));
        for row in rows.split(';').map(str::trim).filter(|r| !r.is_empty()) {
            // `name(arguments)`: the name, and the arguments for the repetition `$($extra)*`;
            // else words, one per placeholder.
            let values: Vec<&str> = match row.split_once('(') {
                Some((name, rest)) => vec![name.trim(), rest.trim_end_matches(')')],
                None => row.split([' ', ',']).filter(|v| !v.is_empty()).collect(),
            };
            assert_eq!(values.len(), placeholders.len(), "row {row}");
            let mut expanded = template.clone();
            for (name, value) in placeholders.iter().zip(&values) {
                expanded = expanded
                    .replace(&format!("$(${name})*"), value)
                    .replace(&format!("${name}"), value);
            }
            items.push_str(&expanded);
        }
    }
    items.replace(
        "pub unsafe extern \"C\" fn",
        "#[no_mangle]\npub unsafe extern \"C\" fn",
    )
}

/// `entry_points` in a file of its own, with the edition's types, for cbindgen.
fn header_source(edition: &str, families: &[(&str, &[&str])]) -> PathBuf {
    let path =
        PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("{edition}_entry_points.rs"));
    std::fs::write(&path, entry_points(edition, families)).unwrap();
    path
}

/// What both headers are: C with `size_t` for `usize`, only `stddef.h` included of the system's
/// headers, usable from C++.
fn c_config() -> cbindgen::Config {
    cbindgen::Config {
        language: cbindgen::Language::C,
        usize_is_size_t: true,
        no_includes: true,
        sys_includes: vec!["stddef.h".into()],
        cpp_compat: true,
        ..Default::default()
    }
}

/// The header cbindgen makes with `config` of the edition's types and entry points.
fn generate_header(
    config: cbindgen::Config,
    edition: &str,
    families: &[(&str, &[&str])],
) -> String {
    let mut out = Vec::new();
    cbindgen::Builder::new()
        .with_config(config)
        // Only the FMI types and entry points: the rest of the crate is not C API.
        .with_src(repo().join("src").join(edition).join("types.rs"))
        .with_src(header_source(edition, families))
        .generate()
        .expect("cbindgen parses the crate")
        .write(&mut out);
    String::from_utf8(out).unwrap()
}

/// The FMI 2.0 functions with their types. The types are the standard's where its
/// `fmi2FunctionTypes.h` is at hand (included before, or on the include path), so that the
/// header compiles beside `fmi2Functions.h` in either order; else the same types of its own,
/// so that a master needs nothing but this header. The enums are plain typedefs, as the
/// standard's are (`fmi2Status`, never `enum fmi2Status`).
fn header() -> String {
    let config = cbindgen::Config {
        include_guard: Some("WHEELSET_HUNTING_H".into()),
        header: Some(
            "/* FMI 2.0 API (common, Co-Simulation, Model Exchange) of the WheelsetHunting, */\n\
             /* BogieFrame, BogieHunting, CarBody and VehicleHunting FMUs, written once in */\n\
             /* src/fmi2/api.rs. */\n\
             /* Generated by cbindgen from src/fmi2 (tests/generated_files.rs): do not edit. */"
                .into(),
        ),
        style: cbindgen::Style::Type,
        ..c_config()
    };
    let generated = generate_header(config, "fmi2", &[]);
    let (start, end) = ("#include <stddef.h>\n", "#ifdef __cplusplus\n");
    let types_from = generated.find(start).expect("stddef.h is included") + start.len();
    let types_to = generated
        .find(end)
        .expect("the functions are in extern \"C\"");
    format!(
        "{}\n\
         /* The standard's types where its headers are at hand, else the same of our own. */\n\
         #if !defined(fmi2FunctionTypes_h) && defined(__has_include)\n\
         #if __has_include(\"fmi2FunctionTypes.h\")\n\
         #include \"fmi2FunctionTypes.h\"\n\
         #endif\n\
         #endif\n\
         #ifndef fmi2FunctionTypes_h\n\
         {}#endif /* fmi2FunctionTypes_h */\n\n{}",
        &generated[..types_from],
        &generated[types_from..types_to].trim_start(),
        &generated[types_to..]
    )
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
        include_guard: Some("WHEELSET_HUNTING_FMI3_H".into()),
        header: Some(
            "/* FMI 3.0 API (common, Co-Simulation, Model Exchange, Scheduled Execution) of */\n\
             /* the WheelsetHunting, BogieFrame, BogieHunting, CarBody and VehicleHunting */\n\
             /* FMUs, from src/fmi3/api.rs. */\n\
             /* Generated by cbindgen from src/fmi3 (tests/generated_files.rs): do not edit. */"
                .into(),
        ),
        includes: vec!["fmi3FunctionTypes.h".into()],
        ..c_config()
    };
    config.export.exclude = standard_types;
    generate_header(
        config,
        "fmi3",
        &[
            ("absent_types", &["get", "set", "type", "kind"]),
            ("clock_functions", &["name", "extra"]),
        ],
    )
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

/// cargo fmt does not reach inside a macro call: the entry points written inside
/// `entry_points!` are held to rustfmt's layout here.
#[test]
fn the_entry_points_are_formatted_as_rustfmt_would() {
    for edition in ["fmi2", "fmi3"] {
        let items: String = api_and_entry_point_items(edition)
            .1
            .trim_start_matches('\n')
            .lines()
            .map(|line| format!("{}\n", line.strip_prefix("    ").unwrap_or(line)))
            .collect();
        let mut rustfmt = Command::new("rustfmt")
            .args(["--edition", "2021", "--emit", "stdout"])
            .stdin(std::process::Stdio::piped())
            .stdout(std::process::Stdio::piped())
            .spawn()
            .expect("rustfmt is installed");
        use std::io::Write;
        rustfmt
            .stdin
            .take()
            .unwrap()
            .write_all(items.as_bytes())
            .unwrap();
        let formatted = rustfmt.wait_with_output().unwrap();
        assert!(
            formatted.status.success(),
            "rustfmt parses the entry points of {edition}"
        );
        let formatted = String::from_utf8(formatted.stdout).unwrap();
        if formatted != items {
            let first = formatted
                .lines()
                .zip(items.lines())
                .position(|(a, b)| a != b)
                .unwrap_or(0);
            panic!(
                "src/{edition}/api.rs: the entry points are not as rustfmt lays them out, from \
                 line {first} of the block: {:?}",
                formatted.lines().nth(first)
            );
        }
    }
}
