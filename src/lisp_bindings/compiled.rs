//! A plan file compiled once and run in many sessions. `spatula project` compiles the plan
//! once per thread and runs it in a new session per world (compiling is about 5 % of a
//! pancake world, a quarter or more of a short plan's). Every session runs the program [`Session::eval_file`] would
//! have compiled, in a clone of the engine it was compiled in, so its outcome is the same.

use std::path::Path;

use steel::compiler::program::RawProgramWithSymbols;

use super::forms::{read_file, SourceFile};
use super::{EvalError, Session, SessionTemplate, Value};

/// A plan file compiled in a session of a template, its definitions not yet made.
pub struct CompiledFile {
    /// The session it was compiled in: its engine knows the file's macros and sources.
    session: Session,
    program: RawProgramWithSymbols,
    file: SourceFile,
}

impl SessionTemplate {
    /// Compiles the file at `path` for sessions of this template ([`CompiledFile::session`],
    /// [`Session::run_compiled`]). An error when the file cannot be read or does not compile
    /// (the error [`Session::eval_file`] would give).
    pub fn compile_file(&self, path: &Path) -> Result<CompiledFile, EvalError> {
        let file = read_file(path)?;
        let mut session = self.session(0)?;
        session.admit(&file.source)?;
        let mut program = None;
        session.run_file(&file, |s| {
            s.run_with(|engine| {
                program = Some(match file.steel_path() {
                    Some(p) => engine.emit_raw_program(file.marked.clone(), p)?,
                    None => engine.emit_raw_program_no_path(file.marked.clone())?,
                });
                Ok(Vec::new())
            })
        })?;
        let program = program.expect("a program once it compiled");
        Ok(CompiledFile {
            session,
            program,
            file,
        })
    }
}

impl CompiledFile {
    /// A new session for running this file, as [`SessionTemplate::session`] makes one.
    pub fn session(&self, seed: u64) -> Result<Session, EvalError> {
        Session::cloned(&self.session.engine, seed, self.session.sandbox())
    }
}

impl Session {
    /// Runs a file compiled by [`SessionTemplate::compile_file`] in this session, one of
    /// the file's own ([`CompiledFile::session`]): what [`Session::eval_file`] of the file
    /// gives, without compiling it.
    pub fn run_compiled(&mut self, file: &CompiledFile) -> Result<Vec<Value>, EvalError> {
        let program = file.program.clone();
        self.run_file(&file.file, |s| {
            s.run_with(|engine| engine.run_raw_program(program))
        })
    }
}
