use super::*;
use twolinks_core::Params;

fn lyapunov_run(size: usize, duration_secs: f64) -> MapRunSpec {
    MapRunSpec {
        quantity: Quantity::Lyapunov,
        duration_secs,
        ..run(size)
    }
}

fn run(size: usize) -> MapRunSpec {
    MapRunSpec {
        quantity: Quantity::Flip,
        size,
        duration_secs: 10.0,
        params: Params::SEED,
    }
}

/// The rows of `canvas` from `top` to `bottom` as the PNG holds them (the map's rows grey).
fn rows(canvas: &Canvas, top: usize, bottom: usize) -> Vec<Vec<u8>> {
    let map_row = vec![7_u8; 3 * canvas.map.map_or(0, |b| b.size)];
    (top..bottom)
        .map(|y| {
            let mut rgb = vec![0; 3 * canvas.width];
            canvas.row(y, Some(&map_row), &mut rgb);
            rgb
        })
        .collect()
}

/// Text's pixels: lighter than the background by more than half the way to the ink.
fn inked(pixel: &[u8]) -> bool {
    pixel
        .iter()
        .zip(FIGURE_BACKGROUND_SRGB)
        .zip(FIGURE_INK_SRGB)
        .all(|((&p, b), i)| u16::from(p) * 2 > u16::from(b) + u16::from(i))
}

/// How many rows of the title line hold ink, read from the picture's pixels above the map.
fn title_ink_rows(canvas: &Canvas) -> usize {
    // The colour bar's heading, and under it the bar and the map, start under the title.
    let top = canvas
        .shapes()
        .iter()
        .find_map(|s| match s {
            Shape::Text { label, ink_y, .. }
                if label.text == twolinks_colour::legend::FLIP_BAR_TITLE =>
            {
                usize::try_from(*ink_y).ok()
            }
            _ => None,
        })
        .expect("the colour bar's heading");
    rows(canvas, 0, top)
        .iter()
        .filter(|row| row.chunks_exact(3).any(inked))
        .count()
}

#[test]
fn the_title_names_the_run_with_its_symbols() {
    // Its numbers are twolinks-colour's number_label, tested there.
    assert_eq!(
        title(&run(8)),
        "first flip time, T = 10 s, g = (0, −9.8) m/s²"
    );
}

#[test]
fn the_legend_surrounds_the_map_without_covering_it() {
    let runs = [4, 63, 256, 2000].into_iter().flat_map(|size| {
        [
            run(size),
            lyapunov_run(size, 10.0),
            lyapunov_run(size, 50.0),
        ]
    });
    for run in runs {
        let size = run.size;
        let canvas = Canvas::with_legend(&run, Some(0.13));
        let block = canvas.map.expect("the map is in it");
        assert!(block.x + size < canvas.width && block.y + size < canvas.height);
        let map_row = vec![7_u8; 3 * size];
        let mut rgb = vec![0; 3 * canvas.width];
        canvas.row(block.y, Some(&map_row), &mut rgb);
        assert_eq!(&rgb[3 * block.x..3 * (block.x + size)], &map_row[..]);
        let to_i64 = |n: usize| i64::try_from(n).expect("small");
        let (x0, y0, side) = (to_i64(block.x), to_i64(block.y), to_i64(size));
        let mut boxes = Vec::new();
        for shape in canvas.shapes() {
            if let Shape::Text {
                label,
                ink_x,
                ink_y,
                ink,
            } = shape
            {
                let [left, top, right, bottom] = ink_box(*ink_x, *ink_y, ink);
                let apart = right <= x0 || left >= x0 + side || bottom <= y0 || top >= y0 + side;
                assert!(apart, "{size}²: {:?} is over the map", label.text);
                assert!(left >= 0 && top >= 0, "{:?} leaves the picture", label.text);
                assert!(
                    right <= to_i64(canvas.width) && bottom <= to_i64(canvas.height),
                    "{size}²: {:?} leaves the picture",
                    label.text
                );
                boxes.push((label.text.clone(), [left, top, right, bottom]));
            }
        }
        // No two labels overlap.
        for (k, (a, [l0, t0, r0, b0])) in boxes.iter().enumerate() {
            for (b, [l1, t1, r1, b1]) in &boxes[k + 1..] {
                let apart = r0 <= l1 || r1 <= l0 || b0 <= t1 || b1 <= t0;
                assert!(apart, "{size}²: {a:?} and {b:?} overlap");
            }
        }
    }
}

#[test]
fn the_title_is_a_fixed_share_of_the_side_with_a_floor() {
    // The PNG's rows above the map, drawn as the writer draws them, measured for ink.
    let mut shares = Vec::new();
    for size in [256, 2048, 8192] {
        let canvas = Canvas::with_legend(&run(size), Some(0.13));
        let ink_px = title_ink_rows(&canvas);
        #[allow(clippy::cast_precision_loss)]
        let share = ink_px as f64 / size as f64;
        assert!(ink_px >= 10, "{size}²: the title is {ink_px} px tall");
        assert!(
            share >= 0.01,
            "{size}²: the title is {ink_px} px, {share:.4} of the side"
        );
        shares.push(share);
    }
    // Scaled to the same width, the 2048² and 8192² pictures' titles are the same height.
    assert!((shares[1] / shares[2] - 1.0).abs() < 0.05, "{shares:?}");
    // The picture grows with the map, and the map keeps most of it.
    for size in [512, 8192] {
        let canvas = Canvas::with_legend(&run(size), Some(0.13));
        #[allow(clippy::cast_precision_loss)]
        let share = size as f64 / canvas.width as f64;
        assert!(share > 0.6, "{size}²: the map is {share:.2} of the width");
    }
}

#[test]
fn the_text_is_anti_aliased() {
    let canvas = Canvas::with_legend(&run(256), Some(0.13));
    let top = canvas.map.map_or(0, |b| b.y);
    let between = rows(&canvas, 0, top)
        .iter()
        .flat_map(|row| row.chunks_exact(3).map(<[u8]>::to_vec).collect::<Vec<_>>())
        .filter(|p| p[..] != FIGURE_BACKGROUND_SRGB && p[..] != FIGURE_INK_SRGB)
        .count();
    assert!(between > 50, "{between} partly covered pixels in the title");
}

#[test]
fn the_colour_bar_ticks_stand_clear_of_their_labels() {
    // A tick that touches its label reads as a minus sign: "-10 s".
    for size in [16, 256, 4096] {
        let canvas = Canvas::with_legend(&run(size), Some(0.13));
        let t = Metrics::for_map(size).text_px;
        let seconds: Vec<(&Label, [i64; 4])> = canvas
            .shapes()
            .iter()
            .filter_map(|s| match s {
                Shape::Text {
                    label,
                    ink_x,
                    ink_y,
                    ink,
                } if label.text.ends_with(" s") => Some((label, ink_box(*ink_x, *ink_y, ink))),
                _ => None,
            })
            .collect();
        assert!(
            seconds.len() >= 3,
            "{size}²: {} second labels",
            seconds.len()
        );
        for (label, [left, top, _, bottom]) in seconds {
            let tick_end = canvas
                .shapes()
                .iter()
                .filter_map(|s| match *s {
                    Shape::Rect {
                        x,
                        y,
                        width,
                        rgb: FIGURE_INK_SRGB,
                        ..
                    } => Some((x + width, y)),
                    _ => None,
                })
                .filter(|&(_, y)| {
                    let y = i64::try_from(y).expect("small");
                    (top..bottom).contains(&y)
                })
                .map(|(end, _)| i64::try_from(end).expect("small"))
                .filter(|&end| end <= left)
                .max()
                .expect("a tick beside each label");
            #[allow(clippy::cast_precision_loss)]
            let gap = (left - tick_end) as f64;
            assert!(
                gap >= 0.3 * t,
                "{size}²: {:?} is {gap} px from its tick (text {t} px)",
                label.text
            );
        }
    }
}

#[test]
fn the_corner_legend_is_one_size_whatever_the_map() {
    let small = Canvas::legend_only(&run(64), Some(0.13));
    let huge = Canvas::legend_only(&run(65536), Some(0.13));
    assert_eq!((small.width, small.height), (huge.width, huge.height));
    assert!(small.map.is_none());
    let ink = title_ink_rows(&small);
    assert!((12..=20).contains(&ink), "the corner's title is {ink} px");
}

#[test]
fn the_lyapunov_bar_has_seconds_per_tau_and_the_regular_end_marked() {
    for (size, duration_secs) in [(16, 10.0), (512, 50.0)] {
        let run = lyapunov_run(size, duration_secs);
        let canvas = Canvas::with_legend(&run, Some(0.13));
        let texts: Vec<&str> = canvas
            .shapes()
            .iter()
            .filter_map(|s| match s {
                Shape::Text { label, .. } => Some(label.text.as_str()),
                _ => None,
            })
            .collect();
        assert_eq!(
            texts[0],
            format!(
                "finite-time Lyapunov exponent, T = {} s, g = (0, −9.8) m/s²",
                number_label(duration_secs)
            )
        );
        let per_sec = texts.iter().filter(|t| t.ends_with(" s⁻¹")).count();
        let per_tau = texts.iter().filter(|t| t.ends_with("/τ")).count();
        assert!(per_sec >= 3 && per_tau >= 2, "{texts:?}");
        let regular = duration_secs.ln() / duration_secs;
        let key = format!("regular: λ_T ≲ ln(T)/T = {} s⁻¹", number_label(regular));
        assert!(texts.contains(&key.as_str()), "{texts:?}");
        // The mark crosses the bar at ln(T)/T: an ink line as wide as the bar.
        let Some(&Shape::Bar {
            x,
            y,
            width,
            height,
            ..
        }) = canvas
            .shapes()
            .iter()
            .find(|s| matches!(s, Shape::Bar { .. }))
        else {
            panic!("a colour bar");
        };
        let top = run.lyapunov_top_per_sec();
        let expected_y = f(y) + (1.0 - regular / top) * f(height - 1);
        let mark = canvas.shapes().iter().any(|s| {
            matches!(*s, Shape::Rect { x: mx, y: my, width: mw, rgb: FIGURE_INK_SRGB, .. }
                if mx == x && mw == width && (f(my) - expected_y).abs() <= 2.0)
        });
        assert!(mark, "{size}²: no mark at ln(T)/T");
    }
}

/// The legend's words and numbers of the runs in tests/fixtures/map-legend.json, which the page's
/// legend is tested against too (tests/unit/map-legend.test.ts): the same window, the same text.
#[test]
fn the_legend_says_what_the_pages_says() {
    let table: serde_json::Value = serde_json::from_str(include_str!(
        "../../../../../tests/fixtures/map-legend.json"
    ))
    .expect("map-legend.json parses");
    let cases = table["cases"].as_array().expect("a list of cases");
    assert!(cases.len() >= 2);
    for case in cases {
        let number = |key: &str| case[key].as_f64().expect("a number");
        let quantity = match case["quantity"].as_str() {
            Some("flip") => Quantity::Flip,
            Some("lyapunov") => Quantity::Lyapunov,
            other => panic!("no quantity {other:?}"),
        };
        let run = MapRunSpec {
            quantity,
            duration_secs: number("tSecs"),
            ..run(512)
        };
        let top = match quantity {
            Quantity::Flip => run.duration_secs,
            Quantity::Lyapunov => run.lyapunov_top_per_sec(),
        };
        assert!((top - number("top")).abs() < 1e-9, "the bar's top is {top}");
        let canvas = Canvas::with_legend(&run, Some(number("tauSecs")));
        let mut texts: Vec<String> = canvas
            .shapes()
            .iter()
            .filter_map(|s| match s {
                Shape::Text { label, .. } => Some(label.text.clone()),
                _ => None,
            })
            .skip(1) // the title line, the CLI's alone
            .collect();
        texts.sort();
        let mut expected: Vec<String> = case["labels"]
            .as_array()
            .expect("labels")
            .iter()
            .map(|v| v.as_str().expect("a label").to_owned())
            .collect();
        expected.sort();
        assert_eq!(texts, expected, "{:?}", case["quantity"]);
    }
}
