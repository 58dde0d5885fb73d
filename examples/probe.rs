fn main() {
    let mut s = spatula::Session::new().unwrap();
    let src = std::fs::read_to_string(std::env::args().nth(1).unwrap()).unwrap();
    s.eval(&src).unwrap();
    for name in [
        "t-hash-get",
        "t-hash-insert",
        "t-struct",
        "t-closure",
        "t-unify",
        "t-walk",
        "t-split",
        "t-reify",
        "t-cons",
        "t-native",
    ] {
        let t = std::time::Instant::now();
        let r = s.call(name, &[]);
        println!(
            "{name}: {:?} {:?}",
            t.elapsed() / 10000,
            r.map(|v| v.to_string()).unwrap_or_else(|e| e.message)
        );
    }
}
