//! Nothing here: the importer check is the integration test in `tests/`.
