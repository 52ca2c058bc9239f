//! The FMUs' documentation/index.html carries the text of docs/fmu-*.md:
//! every heading, paragraph, list item and table cell of the Markdown must
//! appear in the page word for word, so the two cannot diverge.

use std::path::Path;

/// The visible text of an HTML page, whitespace collapsed.
fn html_text(html: &str) -> String {
    let mut text = String::new();
    let mut in_tag = false;
    for c in html.chars() {
        match c {
            '<' => in_tag = true,
            '>' => in_tag = false,
            _ if !in_tag => text.push(c),
            _ => {}
        }
    }
    let text = text
        .replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&quot;", "\"")
        .replace("&#39;", "'")
        .replace("&amp;", "&");
    collapse(&text)
}

fn collapse(text: &str) -> String {
    text.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// The text pieces of a Markdown file: headings, paragraphs, list items,
/// table cells, without their Markdown syntax.
fn markdown_pieces(markdown: &str) -> Vec<String> {
    let mut pieces = Vec::new();
    let mut current = String::new();
    let flush = |current: &mut String, pieces: &mut Vec<String>| {
        let piece = collapse(&current.replace(['`', '*'], ""));
        if !piece.is_empty() {
            pieces.push(piece);
        }
        current.clear();
    };
    for line in markdown.lines() {
        let trimmed = line.trim();
        if trimmed.is_empty() {
            flush(&mut current, &mut pieces);
        } else if let Some(row) = trimmed.strip_prefix('|') {
            flush(&mut current, &mut pieces);
            if !row.chars().all(|c| matches!(c, '|' | '-' | ':' | ' ')) {
                for cell in row.split('|') {
                    current.push_str(cell);
                    flush(&mut current, &mut pieces);
                }
            }
        } else if trimmed.starts_with('#') || trimmed.starts_with("- ") {
            flush(&mut current, &mut pieces);
            current.push_str(trimmed.trim_start_matches('#').trim_start_matches("- "));
            current.push(' ');
        } else {
            current.push_str(trimmed);
            current.push(' ');
        }
    }
    flush(&mut current, &mut pieces);
    pieces
}

fn assert_carries(page: &str, doc: &str) {
    let markdown = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(doc))
        .unwrap_or_else(|e| panic!("{doc}: {e}"));
    let text = html_text(page);
    let pieces = markdown_pieces(&markdown);
    assert!(pieces.len() > 20, "{doc}: only {} pieces", pieces.len());
    for piece in pieces {
        assert!(text.contains(&piece), "{doc}: not in the page: {piece:?}");
    }
}

#[test]
fn the_track_page_carries_docs_fmu_track() {
    assert_carries(
        &fmu_build::documentation::generate(4),
        "../docs/fmu-track.md",
    );
}

#[test]
fn the_vehicle_page_carries_docs_fmu_vehicle() {
    assert_carries(
        &fmu_build::vehicle_documentation::generate(),
        "../docs/fmu-vehicle.md",
    );
}

#[test]
fn the_contact_page_carries_docs_fmu_track_contact() {
    assert_carries(
        &fmu_build::documentation::generate_contact(),
        "../docs/fmu-track-contact.md",
    );
}

#[test]
fn the_force_in_vehicle_page_carries_docs_fmu_vehicle_force_in() {
    assert_carries(
        &fmu_build::vehicle_documentation::generate_force_in(),
        "../docs/fmu-vehicle-force-in.md",
    );
}

#[test]
fn a_changed_text_is_noticed() {
    let page = fmu_build::documentation::generate(4);
    let text = html_text(&page);
    assert!(text.contains("positive downward"));
    assert!(!text.contains("runs stably for the default track"));
}
