//! Hub-height wind file reader.
