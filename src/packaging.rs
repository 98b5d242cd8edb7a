//! Packaging of FMUs: modelDescription.xml and .fmu archives.
