//! FAST furl file reader.
