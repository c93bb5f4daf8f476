//! The generated equations and their non-zero derivatives, pinned for every
//! block of the catalog. Review a changed snapshot as code: it is the
//! mathematics the block solves.

#[test]
fn every_block_equations() {
    for entry in hydro::lib::catalog::catalog() {
        let name: String = entry
            .name
            .chars()
            .map(|c| {
                if c.is_ascii_alphanumeric() {
                    c.to_ascii_lowercase()
                } else {
                    '_'
                }
            })
            .collect();
        // readable next to the manual: no expression runs on for pages
        for line in entry.info.equations_text.lines() {
            assert!(
                line.chars().count() <= 200,
                "{}: a printout line of {} characters: {line}",
                entry.name,
                line.chars().count()
            );
        }
        insta::with_settings!({ snapshot_suffix => name, prepend_module_to_snapshot => false }, {
            insta::assert_snapshot!("equations", entry.info.equations_text);
        });
    }
}
