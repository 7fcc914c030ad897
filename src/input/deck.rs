//! The whole deck: the primary file and every file it names.
