//! `curvefast plot`: SVG and PNG of channels from `.out` files.

use std::process::Command;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");
const EXE: &str = env!("CARGO_BIN_EXE_curvefast");

#[test]
fn plots_channels_of_two_files_to_svg_and_png() {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("plot_cli");
    std::fs::create_dir_all(&dir).unwrap();
    let a = format!("{ROOT}/regression/fast-v7.00.01a/Test12.out");
    let b = format!("{ROOT}/regression/fast-v7.00.01a/Test11.out");
    let (svg, png) = (dir.join("p.svg"), dir.join("p.png"));
    let o = Command::new(EXE)
        .args(["plot", &a, &b, "-c", "OoPDefl3,LSShftFya", "-o", svg.to_str().unwrap(), "-o", png.to_str().unwrap(), "--from", "8"])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s = std::fs::read_to_string(&svg).unwrap();
    assert!(s.starts_with("<?xml") && s.trim_end().ends_with("</svg>"));
    assert!(s.contains(">OoPDefl3</text>") && s.contains(">LSShftFya</text>"));
    assert!(s.contains(">Test12.out</text>") && s.contains(">Test11.out</text>"));
    // Two panels of two lines each, plus grid and frame lines.
    assert!(s.matches("stroke-width=\"1.5\"").count() == 4);
    let p = std::fs::read(&png).unwrap();
    assert_eq!(&p[..8], b"\x89PNG\r\n\x1a\n");
    assert_eq!(u32::from_be_bytes(p[16..20].try_into().unwrap()), 900);
    assert_eq!(u32::from_be_bytes(p[20..24].try_into().unwrap()), 600);
    // A missing channel is an error naming it.
    let o = Command::new(EXE).args(["plot", &a, "-c", "Nope", "-o", svg.to_str().unwrap()]).output().unwrap();
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("no channel Nope"));
}
