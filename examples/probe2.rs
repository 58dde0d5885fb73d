fn main() {
    let t = std::time::Instant::now();
    let mut s = match spatula::Session::new() {
        Ok(s) => s,
        Err(e) => {
            println!("{:?}", e);
            return;
        }
    };
    eprintln!("session {:?}", t.elapsed());
    let path = std::env::args().nth(1).unwrap();
    let src = std::fs::read_to_string(&path).unwrap();
    for form in src.split("\n;;;\n") {
        let t = std::time::Instant::now();
        match s.eval(form) {
            Ok(vals) => {
                for v in vals {
                    if !v.is_void() {
                        println!("=> {v}");
                    }
                }
            }
            Err(err) => {
                println!(
                    "ERR [{}] {}\n{}",
                    err.location.clone().unwrap_or_default(),
                    err.message,
                    err.report
                );
            }
        }
        eprintln!("  ({:?})", t.elapsed());
    }
}
