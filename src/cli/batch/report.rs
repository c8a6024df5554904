//! A batch's reports: one JSON document (every job's status, timings, figures and files) and
//! JUnit XML for CI systems (a failed comparison is a `<failure>`, a job that could not render
//! an `<error>`).

use std::fmt::Write as _;

use super::runner::JobResult;
use glint::compare::json_number;

fn json_path(p: &std::path::Path) -> String {
    serde_json::Value::String(p.display().to_string()).to_string()
}

fn json_text(s: &str) -> String {
    serde_json::Value::String(s.to_string()).to_string()
}

/// The JSON report.
pub fn json(results: &[JobResult], shard: (usize, usize), seconds: f64) -> String {
    let count = |status: &str| results.iter().filter(|r| r.status == status).count();
    let mut jobs = Vec::new();
    for r in results {
        let mut fields = vec![
            format!("\"index\":{}", r.job.index),
            format!("\"name\":{}", json_text(&r.job.name)),
            format!("\"scene\":{}", r.job.scene.as_deref().map_or("null".into(), json_path)),
            format!("\"status\":\"{}\"", r.status),
            format!("\"message\":{}", json_text(&r.message)),
            format!("\"outputs\":[{}]", r.outputs.iter().map(|p| json_path(p)).collect::<Vec<_>>().join(",")),
            format!("\"render_ms\":{:.1}", r.render_ms),
            format!("\"compare_ms\":{:.1}", r.compare_ms),
        ];
        if let Some(expected) = &r.job.expected {
            fields.push(format!("\"expected\":{}", json_path(expected)));
            fields.push(format!("\"metric\":\"{}\"", r.job.metric.name()));
        }
        if let Some((c, value, threshold)) = &r.comparison {
            fields.push(format!("\"value\":{},\"threshold\":{}", json_number(*value), json_number(*threshold)));
            fields.push(format!(
                "\"flip\":{},\"db\":{},\"psnr\":{},\"max\":{}",
                json_number(c.flip),
                json_number(c.db),
                json_number(c.psnr),
                json_number(c.max)
            ));
        }
        if let Some(diff) = &r.diff {
            fields.push(format!("\"diff\":{}", json_path(diff)));
        }
        jobs.push(format!("{{{}}}", fields.join(",")));
    }
    format!(
        "{{\"shard\":\"{}/{}\",\"jobs\":[{}],\"passed\":{},\"failed\":{},\"rendered\":{},\"errors\":{},\"seconds\":{seconds:.3}}}\n",
        shard.0,
        shard.1,
        jobs.join(","),
        count("passed"),
        count("failed"),
        count("rendered"),
        count("error")
    )
}

fn xml_escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// The JUnit XML report: one test case per job.
pub fn junit(results: &[JobResult], seconds: f64) -> String {
    let failures = results.iter().filter(|r| r.status == "failed").count();
    let errors = results.iter().filter(|r| r.status == "error").count();
    let mut xml = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        xml,
        "<testsuite name=\"glint batch\" tests=\"{}\" failures=\"{failures}\" errors=\"{errors}\" time=\"{seconds:.3}\">",
        results.len()
    );
    for r in results {
        let time = (r.render_ms + r.compare_ms) / 1e3;
        let _ = write!(
            xml,
            "  <testcase classname=\"glint.batch\" name=\"{}\" time=\"{time:.3}\"",
            xml_escape(&r.job.name)
        );
        match r.status {
            "failed" => {
                let _ = writeln!(xml, ">\n    <failure message=\"{}\"/>\n  </testcase>", xml_escape(&r.message));
            }
            "error" => {
                let _ = writeln!(xml, ">\n    <error message=\"{}\"/>\n  </testcase>", xml_escape(&r.message));
            }
            _ => xml.push_str("/>\n"),
        }
    }
    xml.push_str("</testsuite>\n");
    xml
}
