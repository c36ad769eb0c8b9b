//! MSC's shell-to-solid connector `RSSCON`: the edge of a shell element tied to the face
//! of a solid element by multipoint constraints of the m-set (always active, like the
//! rigid elements).
//!
//! | 1 | 2 | 3 | 4 | 5 | 6 | 7 | 8 | 9 |
//! |---|---|---|---|---|---|---|---|---|
//! | RSSCON | RBID | TYPE | ES1 | EA1 | EB1 | ES2 | EA2 | EB2 |
//!
//! - `TYPE` = `ELEM` (the default): ES1 is a shell element (CQUAD4, CTRIA3, CQUAD8,
//!   CTRIA6, ...), EA1 a solid element (CHEXA, CPENTA, CTETRA); EB1 and the rest blank.
//!   Each grid of the shell that lies on a line joining two grids of the solid roughly
//!   along the shell normal (within 5 % of that line's length of it, between its ends) is
//!   tied to the longest such line.
//! - `TYPE` = `GRID`: shell grid ES1 tied to the line from solid grid EA1 to solid grid EB1;
//!   a second triple ES2, EA2, EB2 may follow. The shell grid may be EA or EB itself.
//! - The tie (the shell grid `S` at `t` along `d = x_B - x_A`): the translations follow
//!   the line, `u_S = (1 - t) u_A + t u_B`; the rotations other than the one about `d` are
//!   the line's, `theta_S = d x (u_B - u_A) / |d|^2`; the rotation about `d` (the shell's
//!   drilling rotation) stays free. All six (five) shell DOFs are dependent.
//! - Not modelled: MSC's Poisson's-ratio correction of the translations and the moving
//!   of the shell grids onto the solid face (PARAM TOLRSC); a shell grid off the line by
//!   more than 5 % of its length is an error at the card.

use super::reader::CardReader;
use super::CardId;
use crate::diag::Span;

/// A shell grid tied to the line from solid grid `a` to solid grid `b`.
#[derive(Clone, Debug, PartialEq)]
pub struct ShellSolidLink {
    pub shell: (u32, Span),
    pub a: (u32, Span),
    pub b: (u32, Span),
}

#[derive(Clone, Debug, PartialEq)]
pub enum RssconKind {
    /// TYPE = ELEM: the shell element and the solid element it meets.
    Elements {
        shell: (u32, Span),
        solid: (u32, Span),
    },
    /// TYPE = GRID: one or two grid triples.
    Grids(Vec<ShellSolidLink>),
}

#[derive(Clone, Debug, PartialEq)]
pub struct Rsscon {
    pub eid: u32,
    pub kind: RssconKind,
    pub card: CardId,
}

impl Rsscon {
    pub fn parse(r: &mut CardReader, card: CardId) -> Rsscon {
        let eid = r.id(2, "RBID");
        let ty = r
            .opt_choice(3, "TYPE", &["ELEM", "GRID"])
            .unwrap_or_else(|| "ELEM".to_string());
        let kind = if ty == "GRID" {
            let mut links = Vec::new();
            for (k, names) in [["ES1", "EA1", "EB1"], ["ES2", "EA2", "EB2"]]
                .iter()
                .enumerate()
            {
                let pos = 4 + 3 * k;
                if k == 1 && (pos..pos + 3).all(|p| r.text_at(p).is_empty()) {
                    break;
                }
                let s = r.id(pos, names[0]);
                let a = r.id(pos + 1, names[1]);
                let b = r.id(pos + 2, names[2]);
                if a == b && r.ok() {
                    r.error(
                        pos + 2,
                        names[2],
                        "the two solid grids of a shell-to-solid tie must differ",
                        "the same grid as EA",
                    );
                }
                links.push(ShellSolidLink {
                    shell: (s, r.span(pos)),
                    a: (a, r.span(pos + 1)),
                    b: (b, r.span(pos + 2)),
                });
            }
            RssconKind::Grids(links)
        } else {
            let shell = r.id(4, "ES1");
            let solid = r.id(5, "EA1");
            RssconKind::Elements {
                shell: (shell, r.span(4)),
                solid: (solid, r.span(5)),
            }
        };
        r.no_more(10);
        Rsscon { eid, kind, card }
    }
}
