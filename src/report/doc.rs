//! A report as a list of blocks, rendered to Markdown (images as files beside it) and to one
//! self-contained HTML page (images inline as base64 data URIs: no network, no other files).

use base64::Engine;

/// One block of a report.
#[derive(Debug, Clone, PartialEq)]
pub enum Block {
    /// Level 1 to 3.
    Heading(u8, String),
    Paragraph(String),
    Table {
        header: Vec<String>,
        rows: Vec<Vec<String>>,
    },
    /// A PNG written beside report.md as `file`, inlined in the HTML.
    Image {
        file: String,
        alt: String,
        png: Vec<u8>,
    },
    /// Preformatted text (the case file).
    Code(String),
}

/// The report: a title and its blocks.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Document {
    pub title: String,
    pub blocks: Vec<Block>,
}

fn md_cell(s: &str) -> String {
    s.replace('|', "\\|").replace('\n', " ")
}

fn html(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

impl Document {
    pub fn push(&mut self, block: Block) {
        self.blocks.push(block);
    }

    /// The images to write beside the Markdown file: (file name, PNG bytes).
    pub fn images(&self) -> impl Iterator<Item = (&str, &[u8])> {
        self.blocks.iter().filter_map(|b| match b {
            Block::Image { file, png, .. } => Some((file.as_str(), png.as_slice())),
            _ => None,
        })
    }

    pub fn markdown(&self) -> String {
        let mut s = format!("# {}\n", self.title);
        for b in &self.blocks {
            s.push('\n');
            match b {
                Block::Heading(level, text) => {
                    s.push_str(&format!("{} {text}\n", "#".repeat(*level as usize + 1)))
                }
                Block::Paragraph(text) => s.push_str(&format!("{text}\n")),
                Block::Table { header, rows } => {
                    let line = |cells: &[String]| {
                        let cells: Vec<String> = cells.iter().map(|c| md_cell(c)).collect();
                        format!("| {} |\n", cells.join(" | "))
                    };
                    s.push_str(&line(header));
                    s.push_str(&format!("|{}\n", "---|".repeat(header.len())));
                    for r in rows {
                        s.push_str(&line(r));
                    }
                }
                Block::Image { file, alt, .. } => s.push_str(&format!("![{alt}]({file})\n")),
                Block::Code(text) => s.push_str(&format!("```\n{}\n```\n", text.trim_end())),
            }
        }
        s
    }

    pub fn html(&self) -> String {
        let mut s = format!(
            "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{}</title>\n<style>\n\
body {{ font-family: sans-serif; max-width: 960px; margin: 2em auto; color: #222; }}\n\
table {{ border-collapse: collapse; margin: 1em 0; }}\n\
th, td {{ border: 1px solid #bbb; padding: 0.25em 0.6em; text-align: left; }}\n\
th {{ background: #eee; }}\nimg {{ max-width: 100%; }}\npre {{ background: #f6f6f6; padding: 1em; overflow-x: auto; }}\n\
</style>\n</head>\n<body>\n<h1>{}</h1>\n",
            html(&self.title),
            html(&self.title)
        );
        let b64 = base64::engine::general_purpose::STANDARD;
        for b in &self.blocks {
            match b {
                Block::Heading(level, text) => {
                    let n = level + 1;
                    s.push_str(&format!("<h{n}>{}</h{n}>\n", html(text)))
                }
                Block::Paragraph(text) => s.push_str(&format!("<p>{}</p>\n", html(text))),
                Block::Table { header, rows } => {
                    s.push_str("<table>\n<tr>");
                    for h in header {
                        s.push_str(&format!("<th>{}</th>", html(h)));
                    }
                    s.push_str("</tr>\n");
                    for r in rows {
                        s.push_str("<tr>");
                        for c in r {
                            s.push_str(&format!("<td>{}</td>", html(c)));
                        }
                        s.push_str("</tr>\n");
                    }
                    s.push_str("</table>\n");
                }
                Block::Image { alt, png, .. } => s.push_str(&format!(
                    "<figure><img alt=\"{}\" src=\"data:image/png;base64,{}\"><figcaption>{}</figcaption></figure>\n",
                    html(alt),
                    b64.encode(png),
                    html(alt)
                )),
                Block::Code(text) => s.push_str(&format!("<pre>{}</pre>\n", html(text))),
            }
        }
        s.push_str("</body>\n</html>\n");
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn markdown_and_html_of_each_block() {
        let doc = Document {
            title: "R <1>".into(),
            blocks: vec![
                Block::Heading(1, "Forces".into()),
                Block::Paragraph("a & b".into()),
                Block::Table {
                    header: vec!["x".into(), "y".into()],
                    rows: vec![vec!["1".into(), "a|b".into()]],
                },
                Block::Image {
                    file: "f.png".into(),
                    alt: "plot".into(),
                    png: vec![1, 2, 3],
                },
                Block::Code("k: v\n".into()),
            ],
        };
        let md = doc.markdown();
        assert!(md.starts_with("# R <1>\n\n## Forces\n\na & b\n"), "{md}");
        assert!(md.contains("| x | y |\n|---|---|\n| 1 | a\\|b |\n"), "{md}");
        assert!(md.contains("![plot](f.png)\n"));
        assert!(md.contains("```\nk: v\n```\n"));
        let h = doc.html();
        assert!(h.contains("<title>R &lt;1&gt;</title>"));
        assert!(h.contains("<h2>Forces</h2>") && h.contains("<p>a &amp; b</p>"));
        assert!(h.contains("src=\"data:image/png;base64,AQID\""), "{h}");
        assert!(!h.contains("http"), "no network references");
        assert_eq!(
            doc.images().collect::<Vec<_>>(),
            [("f.png", &[1u8, 2, 3][..])]
        );
    }
}
