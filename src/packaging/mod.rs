//! Packaging of FMUs: `modelDescription.xml`, documentation and `.fmu` archives.
//!
//! An FMU is a zip archive with `modelDescription.xml` (generated from the model's variables
//! table), `binaries/linux64/<modelIdentifier>.so` (this crate's cdylib, which serves every
//! model and picks one by GUID), `documentation/index.html` (variables table, conventions,
//! an example), `model.png` (a drawing of the model) and, for the models of
//! [`ModelInfo::has_reference`], the cross-check reference results under
//! `extra/reference/` (the shipped copies of `reference/<Model>/`, byte for byte).
#![forbid(unsafe_code)]
#![deny(missing_docs)]

mod drawing;

use crate::fmi::model::{ModelInfo, Picture};
use crate::fmi::model_description::{causality_name, escape, initial_name, model_description_xml, real_text, variability_name};
use crate::fmi::variables::Kind;
use std::io::Write;
use std::path::{Path, PathBuf};
use thiserror::Error;

/// Packaging failures, each naming the file or model concerned.
#[derive(Debug, Error)]
pub enum PackagingError {
    /// The shared library to package is missing.
    #[error("shared library {path} not found (build it with `cargo build --release`): {source}")]
    MissingLibrary {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// A file could not be written.
    #[error("cannot write {path}: {source}")]
    Write {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// The zip archive could not be written.
    #[error("zip archive {path}: {source}")]
    Zip {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        source: zip::result::ZipError,
    },
    /// The model drawing failed.
    #[error("drawing of {model}: {reason}")]
    Drawing {
        /// The model identifier.
        model: &'static str,
        /// Why.
        reason: String,
    },
    /// The reference results could not be read.
    #[error(transparent)]
    Reference(#[from] crate::reference::ReferenceError),
    /// The golden modelDescription.xml is stale.
    #[error("golden copy {path} differs from the generated modelDescription.xml of {model}; regenerate with `cargo run --release -- package --update-golden`")]
    GoldenMismatch {
        /// The file.
        path: PathBuf,
        /// The model identifier.
        model: &'static str,
    },
}

/// The variables of a model as an HTML table (from the variables table).
pub fn variables_table_html(info: &ModelInfo) -> String {
    let mut html = String::from(
        "<table>\n<tr><th>name</th><th>value reference</th><th>causality</th><th>variability</th><th>initial</th><th>type</th><th>unit</th><th>display unit</th><th>start</th><th>min</th><th>max</th><th>description</th></tr>\n",
    );
    for v in info.variables {
        let opt = |x: Option<String>| x.unwrap_or_default();
        let (ty, unit, display, start, min, max) = match v.kind {
            Kind::Real { start, unit, display_unit, min, max } => (
                "Real",
                opt(unit.map(|u| u.name.to_string())),
                opt(display_unit.map(str::to_string)),
                opt(start.map(real_text)),
                opt(min.map(real_text)),
                opt(max.map(real_text)),
            ),
            Kind::Integer { start, min, max } => (
                "Integer",
                String::new(),
                String::new(),
                opt(start.map(|x| x.to_string())),
                opt(min.map(|x| x.to_string())),
                opt(max.map(|x| x.to_string())),
            ),
            Kind::Boolean { start } => ("Boolean", String::new(), String::new(), opt(start.map(|x| x.to_string())), String::new(), String::new()),
            Kind::String { start } => ("String", String::new(), String::new(), opt(start.map(str::to_string)), String::new(), String::new()),
        };
        html.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            escape(v.name),
            v.value_reference,
            causality_name(v.causality),
            variability_name(v.variability),
            v.initial.map(initial_name).unwrap_or(""),
            ty,
            escape(&unit),
            escape(&display),
            escape(&start),
            escape(&min),
            escape(&max),
            escape(v.description)
        ));
    }
    html.push_str("</table>\n");
    html
}

/// `documentation/index.html` of a model.
pub fn documentation_html(info: &ModelInfo) -> String {
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head><meta charset=\"utf-8\"><title>{name}</title>\n<style>body{{font-family:sans-serif;max-width:70em;margin:auto}} table{{border-collapse:collapse}} td,th{{border:1px solid #999;padding:2px 6px;font-size:90%}} pre{{background:#f4f4f4;padding:8px}}</style></head>\n<body>\n<h1>{name}</h1>\n<p>{description}</p>\n<p>FMI 2.0 co-simulation, GUID <code>{guid}</code>, generated by tankdyn {version}. <img src=\"../model.png\" alt=\"drawing\" style=\"float:right;width:30em\"></p>\n<h2>Variables</h2>\n{table}\n{fragment}\n{reference}</body>\n</html>\n",
        name = escape(info.model_name),
        description = escape(info.description),
        guid = escape(info.guid),
        version = env!("CARGO_PKG_VERSION"),
        table = variables_table_html(info),
        fragment = info.documentation,
        reference = reference_html(info),
    )
}

/// The "Reference results" section of the documentation (models with `has_reference`).
fn reference_html(info: &ModelInfo) -> String {
    if !info.has_reference {
        return String::new();
    }
    let [input, result, opt] = crate::reference::file_names(info.model_identifier);
    let folder = crate::reference::FMU_FOLDER;
    format!(
        "<h2>Reference results</h2>\n<p>In the fmi-cross-check layout, inside this FMU: <code>{folder}/{input}</code> (input table), <code>{folder}/{result}</code> (reference result, time and 10 key outputs) and <code>{folder}/{opt}</code> (StartTime, StopTime, StepSize, RelTol). Default parameters; inputs sampled at each communication point and held over the step (what FMPy's <code>simulate_fmu</code> does); every column should match within RelTol times its largest magnitude. Computed from the tankdyn library (<code>tankdyn reference</code>), not from this FMU; see reference/README.md in the repository.</p>\n"
    )
}

/// Draw `model.png` for a model.
pub fn draw_model_png(info: &ModelInfo, path: &Path) -> Result<(), PackagingError> {
    let drawn = match info.picture {
        Picture::TankSection => drawing::tank_slosh(path),
        Picture::AbsStop => drawing::abs_controller(path),
        Picture::VehicleSide => drawing::tank_vehicle(path),
        Picture::None => Err("the model has no picture".to_string()),
    };
    drawn.map_err(|reason| PackagingError::Drawing { model: info.model_identifier, reason })
}


/// The cdylib next to the running executable (`target/release/libtankdyn.so` for
/// `cargo run --release`).
pub fn default_library_path() -> PathBuf {
    let exe = std::env::current_exe().unwrap_or_default();
    let dir = exe.parent().map(Path::to_path_buf).unwrap_or_default();
    // test executables live in target/<profile>/deps
    let dir = if dir.ends_with("deps") { dir.parent().map(Path::to_path_buf).unwrap_or(dir) } else { dir };
    dir.join("libtankdyn.so")
}

/// Write `<out_dir>/<modelIdentifier>.fmu` and return its path (no `extra/` files).
pub fn write_fmu(info: &ModelInfo, library: &Path, out_dir: &Path) -> Result<PathBuf, PackagingError> {
    write_fmu_with_extra(info, library, out_dir, &[])
}

/// The `extra/` entries of a model's FMU: `extra/reference/<file>` for each shipped reference
/// file in `<reference_dir>/<Model>/` (an error if one is missing), none for other models.
pub fn reference_entries(reference_dir: &Path, info: &ModelInfo) -> Result<Vec<(String, Vec<u8>)>, PackagingError> {
    if !info.has_reference {
        return Ok(Vec::new());
    }
    let files = crate::reference::read_shipped(reference_dir, info.model_identifier)?;
    Ok(files.into_iter().map(|(name, bytes)| (format!("{}/{name}", crate::reference::FMU_FOLDER), bytes)).collect())
}

/// Write `<out_dir>/<modelIdentifier>.fmu` with the additional archive entries `extra`
/// (path in the archive, bytes) and return its path.
pub fn write_fmu_with_extra(info: &ModelInfo, library: &Path, out_dir: &Path, extra: &[(String, Vec<u8>)]) -> Result<PathBuf, PackagingError> {
    let binary = std::fs::read(library).map_err(|source| PackagingError::MissingLibrary { path: library.to_path_buf(), source })?;
    std::fs::create_dir_all(out_dir).map_err(|source| PackagingError::Write { path: out_dir.to_path_buf(), source })?;
    let png_path = out_dir.join(format!(".{}.model.png", info.model_identifier));
    draw_model_png(info, &png_path)?;
    let png = std::fs::read(&png_path).map_err(|source| PackagingError::Write { path: png_path.clone(), source })?;
    let _ = std::fs::remove_file(&png_path);
    let fmu_path = out_dir.join(format!("{}.fmu", info.model_identifier));
    let file = std::fs::File::create(&fmu_path).map_err(|source| PackagingError::Write { path: fmu_path.clone(), source })?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    let entries: Vec<(String, Vec<u8>)> = vec![
        ("modelDescription.xml".into(), model_description_xml(info).into_bytes()),
        (format!("binaries/linux64/{}.so", info.model_identifier), binary),
        ("documentation/index.html".into(), documentation_html(info).into_bytes()),
        ("model.png".into(), png),
    ];
    let entries = entries.into_iter().chain(extra.iter().cloned());
    let zerr = |source| PackagingError::Zip { path: fmu_path.clone(), source };
    for (name, bytes) in entries {
        zip.start_file(name, options).map_err(zerr)?;
        zip.write_all(&bytes).map_err(|source| PackagingError::Write { path: fmu_path.clone(), source })?;
    }
    zip.finish().map_err(zerr)?;
    Ok(fmu_path)
}

/// The TankVehicle + AbsController system: SSP system structure and libcosim's
/// OspSystemStructure, shipped in `ssp/`.
pub const SYSTEM_STRUCTURE_SSD: &str = include_str!("../../ssp/SystemStructure.ssd");
/// libcosim's OspSystemStructure.xml of the system.
pub const OSP_SYSTEM_STRUCTURE: &str = include_str!("../../ssp/OspSystemStructure.xml");
/// The FMUs the system files refer to (`resources/<name>.fmu` in the .ssp, `<name>.fmu` next
/// to OspSystemStructure.xml).
pub const SYSTEM_FMUS: [&str; 2] = ["TankVehicle", "AbsController"];

/// Write `<out_dir>/TankAbs.ssp` (SystemStructure.ssd and the FMUs under resources/) and
/// `<out_dir>/OspSystemStructure.xml`, if every FMU of [`SYSTEM_FMUS`] is in `out_dir`.
/// Returns the .ssp path, or `None` (nothing written) when an FMU is missing.
pub fn write_system_files(out_dir: &Path) -> Result<Option<PathBuf>, PackagingError> {
    let fmus: Vec<PathBuf> = SYSTEM_FMUS.iter().map(|n| out_dir.join(format!("{n}.fmu"))).collect();
    if !fmus.iter().all(|p| p.exists()) {
        return Ok(None);
    }
    let osp = out_dir.join("OspSystemStructure.xml");
    std::fs::write(&osp, OSP_SYSTEM_STRUCTURE).map_err(|source| PackagingError::Write { path: osp.clone(), source })?;
    let ssp = out_dir.join("TankAbs.ssp");
    let file = std::fs::File::create(&ssp).map_err(|source| PackagingError::Write { path: ssp.clone(), source })?;
    let mut zip = zip::ZipWriter::new(file);
    let zerr = |source| PackagingError::Zip { path: ssp.clone(), source };
    let deflated = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    // the FMUs are zip archives already: store them
    let stored = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Stored);
    zip.start_file("SystemStructure.ssd", deflated).map_err(zerr)?;
    zip.write_all(SYSTEM_STRUCTURE_SSD.as_bytes()).map_err(|source| PackagingError::Write { path: ssp.clone(), source })?;
    for (name, path) in SYSTEM_FMUS.iter().zip(&fmus) {
        let bytes = std::fs::read(path).map_err(|source| PackagingError::Write { path: path.clone(), source })?;
        zip.start_file(format!("resources/{name}.fmu"), stored).map_err(zerr)?;
        zip.write_all(&bytes).map_err(|source| PackagingError::Write { path: ssp.clone(), source })?;
    }
    zip.finish().map_err(zerr)?;
    Ok(Some(ssp))
}

/// Path of the golden copy of a model's `modelDescription.xml`.
pub fn golden_path(repo_root: &Path, info: &ModelInfo) -> PathBuf {
    repo_root.join("modelDescription").join(format!("{}.xml", info.model_identifier))
}

/// Rewrite the golden copy from the generated text.
pub fn update_golden(repo_root: &Path, info: &ModelInfo) -> Result<PathBuf, PackagingError> {
    let path = golden_path(repo_root, info);
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).map_err(|source| PackagingError::Write { path: dir.to_path_buf(), source })?;
    }
    std::fs::write(&path, model_description_xml(info)).map_err(|source| PackagingError::Write { path: path.clone(), source })?;
    Ok(path)
}

/// Check the golden copy equals the generated text.
pub fn check_golden(repo_root: &Path, info: &'static ModelInfo) -> Result<(), PackagingError> {
    let path = golden_path(repo_root, info);
    match std::fs::read_to_string(&path) {
        Ok(text) if text == model_description_xml(info) => Ok(()),
        _ => Err(PackagingError::GoldenMismatch { path, model: info.model_identifier }),
    }
}
