// cgnp-coordinator: trains CGNP networks (GA, then hill climbing), evaluating genomes on
// workers over DDS or in this process; monitors the runs on a DDS domain, in the console or
// in a browser (dashboard).
#include <iostream>

#include <CLI/CLI.hpp>

#include "dashboard/dashboard_command.h"
#include "monitor_command.h"
#include "report_command.h"
#include "train_command.h"
#include "util/input_error.h"
#include "util/flag_checks.h"

using cgnp::FiniteRange;
using cgnp::UnsignedInteger64;

int main(int argc, char** argv) {
  CLI::App app{"cgnp-coordinator: trains CGNP networks over DDS"};
  app.require_subcommand(1);
  cgnp::UseOneLineFlagErrors(app, "cgnp-coordinator");

  cgnp::TrainOptions train;
  std::uint64_t seed = 0;
  CLI::App* cmd = app.add_subcommand("train", "Train a network: GA, then hill climbing");
  cmd->add_option("--config", train.config, "Training config (text format)")->required();
  cmd->add_option("--out", train.out, "Output folder")->required();
  cmd->add_option("--preset", train.preset, "A preset of the config (e.g. quick, thesis)");
  CLI::Option* seed_option =
      cmd->add_option("--seed", seed, "GA seed (default: the config's)")->check(UnsignedInteger64());
  std::string optimizer;
  CLI::Option* optimizer_option = cmd->add_option(
      "--optimizer", optimizer, "The optimizer, over the config's ga.optimizer (simple_ga, adaptive_ga, tournament_mu_plus_lambda)");
  cmd->add_option("--local-workers", train.local_workers, "Also start N workers on this machine")->check(CLI::Range(0, 1024));
  cmd->add_flag("--in-process", train.in_process, "Evaluate on threads in this process, without DDS");
  cmd->add_option("--threads", train.threads, "Threads for --in-process (default: usable cores)")->check(CLI::Range(0, 1024));
  cmd->add_option("--seeds", train.seeds,
                  "Train N runs at once, GA seeds S..S+N-1 (S: --seed or the config's), on the same workers; "
                  "OUT/seed_<S>/ each, OUT/seeds.json and a copy of the best run's outputs by training fitness")
      ->check(CLI::Range(1, 64));
  cmd->add_flag("--resume", train.resume, "Continue the run in --out from its checkpoint");
  cmd->add_flag("--force", train.force, "Empty a non-empty --out and start over");
  cmd->add_option("--domain", train.domain, "DDS domain id (default 0)")->check(CLI::Range(0, 232))->envname("CGNP_DOMAIN");
  cmd->add_option("--dds-config", train.dds_config, "Cyclone DDS config (default: configs/dds/loopback.xml)");
  cmd->add_option("--worker-binary", train.worker_binary, "cgnp-worker for --local-workers (default: beside this binary)");
  cmd->add_option("--verify-fraction", train.verify_fraction,
                  "Share of tasks evaluated again on a second worker, 0..1; a worker caught giving a wrong "
                  "result is quarantined and the run ends as if it had never taken part (default: the "
                  "config's dispatch.verify_fraction, 0)")
      ->check(FiniteRange(0.0, 1.0));
  cmd->add_option("--shot-slices", train.shot_slices,
                  "Cut each evaluation into K slices of its runs (1..256) or auto, evaluated as tasks of their "
                  "own and reduced bit-identically; target pursuit only (default: the config's "
                  "dispatch.shot_slices, 1)");

  cgnp::MonitorOptions monitor;
  CLI::App* mon = app.add_subcommand("monitor", "List the runs on a DDS domain and follow them");
  mon->add_flag("--once", monitor.once, "Print what is there and exit");
  mon->add_flag("--json", monitor.json, "Print JSON");
  mon->add_option("--timeout", monitor.timeout_s, "With --once: how long to wait for runs (s)")
      ->check(FiniteRange(0, 86400));
  mon->add_option("--domain", monitor.domain, "DDS domain id (default 0)")->check(CLI::Range(0, 232))->envname("CGNP_DOMAIN");
  mon->add_option("--dds-config", monitor.dds_config, "Cyclone DDS config (default: configs/dds/loopback.xml)");

  cgnp::DashboardOptions dashboard;
  CLI::App* dash = app.add_subcommand("dashboard", "Serve a web view of the runs in folders and on a DDS domain");
  dash->add_option("--runs", dashboard.runs, "A folder of run folders (train --out, a pipeline's, several)");
  dash->add_option("--listen", dashboard.listen,
                   std::string("ADDR:PORT to serve on; port 0 picks a free one (default ") + cgnp::kDefaultListen +
                       "); a non-loopback address needs --token");
  dash->add_option("--token", dashboard.token, "A secret every request must carry (?token=...), 16+ characters")
      ->envname("CGNP_DASHBOARD_TOKEN");
  dash->add_option("--domain", dashboard.domain, "DDS domain id (default 0)")->check(CLI::Range(0, 232))->envname("CGNP_DOMAIN");
  dash->add_option("--dds-config", dashboard.dds_config, "Cyclone DDS config (default: configs/dds/loopback.xml)");
  dash->add_flag("--allow-eval", dashboard.allow_eval,
                 "Let the run page evaluate edited networks (in this process, one at a time, at most 1000 shots)");

  cgnp::ReportOptions report;
  CLI::App* rep = cgnp::AddReportCommand(app, report);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int status = app.exit(e);
    return status == 0 ? 0 : 2;
  }
  if (seed_option->count() > 0) train.seed = seed;
  if (optimizer_option->count() > 0) train.optimizer = optimizer;
  try {
    if (cmd->parsed()) return cgnp::RunTrain(train);
    if (rep->parsed()) return cgnp::RunReport(report);
    if (dash->parsed()) return cgnp::RunDashboard(dashboard);
    return cgnp::RunMonitor(monitor);
  } catch (const cgnp::InputError& e) {
    std::cerr << "cgnp-coordinator: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "cgnp-coordinator: error: " << e.what() << "\n";
    return 1;
  }
}
