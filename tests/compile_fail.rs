//! Compile-fail tests of the `component!` DSL: one file per mistake under
//! `tests/ui/<family>/`, each with its reviewed `.stderr`.

#[test]
fn component_mistakes_are_compile_errors() {
    let t = trybuild::TestCases::new();
    t.compile_fail("tests/ui/*/*.rs");
}
