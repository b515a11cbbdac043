// The run floor without the binary: the verdict codec over the catalogue, the checkpoint
// (resume, refusal of edits), and the merge of units that finish in any order, as rank 0
// of an MPI job receives them.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>

#include "geom/error.hpp"
#include "proofs/claim_file.hpp"
#include "proofs/digest.hpp"
#include "proofs/forms.hpp"
#include "proofs/hermite.hpp"
#include "proofs/proof_store.hpp"
#include "proofs/search.hpp"
#include "proofs/verdict_json.hpp"
#include "reports/text.hpp"
#include "run/checkpoint.hpp"
#include "run/execute.hpp"
#include "run/plan.hpp"
#include "tests/support/scratch.hpp"

namespace proofs = stabgeom::proofs;
namespace run = stabgeom::run;
using proofs::Json;
using stabgeom::test::Scratch;
using stabgeom::test::slurp;
using stabgeom::test::spit;

namespace {

proofs::FileClaim example(const std::string& name) {
  return proofs::load_claim_files({std::string(STABGEOM_EXAMPLES) + "/" + name}).front();
}

run::Item item(const std::string& id) {
  const proofs::Claim* c = proofs::find_claim(id);
  REQUIRE(c);
  return {c, c->parts.get()};
}

run::Job small_job(std::vector<run::Item> items) {
  run::Job job;
  job.kind = run::Kind::verify;
  job.items = std::move(items);
  job.options.budget = 20, job.options.threads = 1;
  return job;
}

std::vector<Json> jsons(const run::Result& r) {
  std::vector<Json> out;
  for (const auto& v : r.verdicts) out.push_back(proofs::to_json(*v.claim, v.verdict));
  return out;
}


// A claim's own verdict: exact instances at each degree lo ... hi, as the sampling gives it.
proofs::Verdict sampled_degrees(const proofs::Claim& c, long lo, long hi) {
  proofs::Verdict own;
  own.id = c.id, own.verdict = proofs::Outcome::confirmed, own.strength = proofs::Strength::exact_instances;
  own.reason = "sampled";
  for (long n = lo; n <= hi; ++n)
    own.degrees.push_back({n, proofs::Outcome::confirmed, proofs::Strength::exact_instances, "", 0, "", 5, ""});
  return own;
}

}  // namespace

TEST_CASE("the verdict codec reads back every verdict of the committed report", "[run][codec]") {
  const Json report = Json::parse(slurp(std::string(STABGEOM_REPORTS) + "/report.json"));
  REQUIRE(report.at("claims").size() == proofs::catalogue().size());
  int parts = 0;
  for (Json j : report["claims"]) {
    INFO(j["id"]);
    for (const char* added : {"rerun", "representative", "plot"}) j.erase(added);  // the report's, not the verdict's
    const proofs::Claim* c = proofs::find_claim(j["id"].get<std::string>());
    REQUIRE(c);
    // A claim judged in parts is written as its worst part: one of them reads it back.
    std::vector<const proofs::Claim*> candidates{c};
    if (c->parts)
      for (const auto& inst : c->parts->instances)
        for (const auto& part : inst.parts) candidates.push_back(&part.claim);
    bool read_back = false;
    for (const proofs::Claim* k : candidates) {
      try {
        const proofs::Verdict v = proofs::verdict_from_json(*k, j, c->parts.get());
        if (proofs::to_json(*k, v) == j) read_back = true;
      } catch (const stabgeom::Error&) {
        // a point of another part: not this one
      }
      if (read_back) break;
    }
    CHECK(read_back);
    parts += c->parts != nullptr;
  }
  CHECK(parts > 20);
  // A name this build does not know is refused, never mapped to a default.
  Json bad = report["claims"][0];
  bad["strength"] = "sort-of";
  CHECK_THROWS_AS(proofs::verdict_from_json(*proofs::find_claim(bad["id"].get<std::string>()), bad, nullptr), proofs::MalformedJson);
}

TEST_CASE("a checkpoint resumes a run with the same verdicts and judges nothing again", "[run][checkpoint]") {
  Scratch s("run_checkpoint");
  const run::Job job = small_job({item("nik23.stodola"), item("nik22.n5.lemma2.necessary"), item("gk23.integral")});
  run::Checkpoint first(s / "cp.json", job.options);
  const run::Result a = run::execute(job, &first, nullptr);
  REQUIRE(a.verdicts.size() == 3);
  CHECK(a.verdicts[0].verdict.verdict == proofs::Outcome::refuted);
  CHECK_FALSE(a.record.units.empty());
  const Json stored = Json::parse(slurp(s / "cp.json"));
  CHECK(stored["done"].size() == 3);
  // Resumed: every verdict from the file, rebuilt and re-checked, none judged again.
  run::Checkpoint second(s / "cp.json", job.options);
  const run::Result b = run::execute(job, &second, nullptr);
  CHECK(b.record.units.empty());
  // Each is marked as resumed, with the file; without the mark, the same verdict.
  run::Result unmarked = b;
  for (auto& v : unmarked.verdicts) {
    CHECK(v.verdict.resumed_from == s / "cp.json");
    v.verdict.resumed_from.clear();
  }
  CHECK(jsons(a) == jsons(unmarked));
  for (std::size_t k = 0; k < 3; ++k)
    CHECK(stabgeom::reports::verdict_text(*a.verdicts[k].claim, a.verdicts[k].verdict) ==
          stabgeom::reports::verdict_text(*unmarked.verdicts[k].claim, unmarked.verdicts[k].verdict));
  // Other options: refused, not mixed in.
  run::Job other = job;
  other.options.budget = 21;
  run::Checkpoint third(s / "cp.json", other.options);
  CHECK_THROWS_WITH(run::execute(other, &third, nullptr), Catch::Contains("written with other options"));
}

TEST_CASE("an edited checkpoint entry is refused, naming the claim", "[run][checkpoint]") {
  Scratch s("run_checkpoint_edit");
  const run::Job job = small_job({item("nik23.stodola")});
  run::Checkpoint cp(s / "cp.json", job.options);
  run::execute(job, &cp, nullptr);
  Json j = Json::parse(slurp(s / "cp.json"));
  j["done"]["nik23.stodola"]["json"]["verdict"] = "confirmed";
  spit(s / "cp.json", j.dump(1));
  run::Checkpoint edited(s / "cp.json", job.options);
  try {
    run::execute(job, &edited, nullptr);
    FAIL("an edited entry was accepted");
  } catch (const stabgeom::Error& e) {
    CHECK(e.id() == "bad-checkpoint");
    CHECK(std::string(e.what()).find("nik23.stodola") != std::string::npos);
  }
}

TEST_CASE("units merged in any order give a plain run's verdict", "[run][merge]") {
  // Rank 0 receives the units of a claim judged in parts in whatever order the ranks
  // finish them; the combined verdict is judge_file_parts's, as in one process.
  const proofs::FileClaim f = example("gauss_lucas.toml");
  const std::vector<run::Item> items{{&f.claim, &f}};
  run::Plan plan(items);
  REQUIRE(plan.units().size() > 3);
  const proofs::SearchOptions so{1, 20, 1, 0, nullptr, false};
  std::vector<Json> results;
  for (const auto& u : plan.units()) {
    const proofs::Claim& c = plan.claim_of(u);
    results.push_back(Json{{"ok", run::unit_result(plan.target_of(u), c, proofs::verify_search(c, so), 0)}});
  }
  std::vector<std::size_t> order(results.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = order.size() - 1 - k;  // last first
  std::optional<std::size_t> done;
  for (const std::size_t u : order) {
    CHECK_FALSE(done);  // the claim is finished only with its last unit
    done = plan.finished(u, results[u]);
  }
  REQUIRE(done == std::size_t{0});
  const run::Rebuilt& merged = plan.combined(0);
  const proofs::Claim* worst = nullptr;
  const proofs::Verdict plain =
      proofs::judge_file_parts(f, [&](const proofs::FileClaim::Part& p) { return proofs::verify_search(p.claim, so); }, worst);
  CHECK(proofs::to_json(*merged.claim, merged.verdict) == proofs::to_json(*worst, plain));
  // The same run through execute, in this process.
  run::Job job = small_job(items);
  const run::Result r = run::execute(job, nullptr, nullptr);
  CHECK(jsons(r).front() == proofs::to_json(*worst, plain));
}

TEST_CASE("every entry of the committed proof store has the digest of its part's input now", "[run][store]") {
  // reports/generated/proofs is the catalogue's store: regenerated with the code
  // (tools/prove_catalogue.sh), every entry must match, or verify would not use it.
  const auto store = proofs::ProofStore::load(STABGEOM_PROOFS, "reports/generated/proofs", "test");
  CHECK(store.problems().empty());
  for (const auto& problem : store.problems()) INFO(problem);
  int matched = 0;
  for (const auto& p : store.proofs()) {
    INFO(p.claim << " (" << p.part << "): " << p.file);
    const proofs::Claim* c = proofs::find_claim(p.claim);
    REQUIRE(c);
    REQUIRE(c->parts);
    const proofs::FileClaim::Part* part = nullptr;
    for (const auto& inst : c->parts->instances)
      for (const auto& x : inst.parts)
        if (x.label == p.part) part = &x;
    REQUIRE(part);
    const auto found = store.lookup(*part);
    using Status = proofs::ProofStore::Found::Status;
    // A proof is found as one; an entry z3 left undecided is never taken for a proof, and
    // is current (neither stale nor broken).
    if (p.answer == "unsat") CHECK(found.status == Status::proved);
    else CHECK((found.status == Status::undecided || found.status == Status::none || found.status == Status::proved));
    // The file is that input, after the comment lines that say how to rerun it.
    std::string why;
    const std::string input = proofs::solver_input(*part, p.format, p.encoding, why);
    const std::string file = slurp(std::string(STABGEOM_PROOFS) + "/" + p.file);
    REQUIRE(file.size() >= input.size());
    CHECK(file.compare(file.size() - input.size(), input.size(), input) == 0);
    matched += found.status == proofs::ProofStore::Found::Status::proved;
  }
  CHECK(matched >= 50);
}

TEST_CASE("a store entry that is stale, malformed or missing its file is never a proof", "[run][store]") {
  Scratch s("run_store");
  const proofs::Claim* stodola = proofs::find_claim("nik23.stodola.corrected");
  REQUIRE(stodola);
  const auto& part = stodola->parts->instances.front().parts.front();  // n = 1
  std::string why;
  const std::string input = proofs::solver_input(part, "smt2", "routh", why);
  REQUIRE_FALSE(input.empty());
  std::filesystem::create_directories(s / "claims");
  spit(s / "claims/n1.smt2", input);
  auto entry = [&](const std::string& digest, const std::string& file) {
    proofs::StoredProof p;
    p.claim = "nik23.stodola.corrected", p.part = part.label, p.format = "smt2", p.encoding = "routh", p.backend = "z3 4.8.12";
    p.digest = digest, p.file = file, p.seconds = 0.1;
    return proofs::to_json(p);
  };
  auto with = [&](std::vector<Json> entries) {
    spit(s / "store.json", Json{{"schema", "stabgeom-proof-store/1"}, {"proofs", entries}}.dump());
    return proofs::ProofStore::load(s.dir.string(), "store", "--store");
  };
  using Status = proofs::ProofStore::Found::Status;
  CHECK(with({entry(proofs::sha256_digest(input), "claims/n1.smt2")}).lookup(part).status == Status::proved);
  CHECK(with({entry(proofs::sha256_digest(input + " "), "claims/n1.smt2")}).lookup(part).status == Status::stale);
  const auto missing = with({entry(proofs::sha256_digest(input), "claims/gone.smt2")});
  CHECK(missing.lookup(part).status == Status::broken);
  CHECK(missing.problems().front().find("is missing") != std::string::npos);
  auto bad = entry(proofs::sha256_digest(input), "claims/n1.smt2");
  bad["format"] = "cvc5";
  const auto malformed = with({bad});
  CHECK(malformed.lookup(part).status == Status::broken);
  CHECK(malformed.proofs().empty());
  // A verdict takes only a proof that matches; a stale one is said, not used.
  proofs::Verdict sampled;
  sampled.id = part.claim.id, sampled.verdict = proofs::Outcome::confirmed, sampled.strength = proofs::Strength::exact_instances;
  sampled.reason = "sampled";
  const auto proved = proofs::with_stored_proof(part, sampled, with({entry(proofs::sha256_digest(input), "claims/n1.smt2")}));
  CHECK(proved.strength == proofs::Strength::proved);
  REQUIRE(proved.stored);
  CHECK(proved.stored->rerun == "z3 store/claims/n1.smt2");
  const auto stale = proofs::with_stored_proof(part, sampled, with({entry(proofs::sha256_digest("x"), "claims/n1.smt2")}));
  CHECK(stale.strength == proofs::Strength::exact_instances);
  CHECK(stale.reason.find("stale") != std::string::npos);
  // A directory that holds no store is bad input.
  std::filesystem::remove(s / "store.json");
  CHECK_THROWS_WITH(proofs::ProofStore::load(s.dir.string(), "store", "--store"), Catch::Contains("[bad-store]"));
}

TEST_CASE("an every-n form argues the degrees that no proof covers, and only when all its lemmas are proved", "[run][store]") {
  const proofs::Claim* thm = proofs::find_claim("nik23.thm3_1");
  REQUIRE(thm);
  proofs::Verdict own = sampled_degrees(*thm, 3, 10);
  own.degrees[4].verdict = proofs::Outcome::refuted;  // n = 7: a refutation stands
  own.degrees[6].strength = proofs::Strength::argued;  // n = 9: the claim's own argument stands
  const auto committed = proofs::ProofStore::load(STABGEOM_PROOFS, "reports/generated/proofs", "test");
  const proofs::Verdict v = proofs::with_forms(*thm, own, committed);
  REQUIRE(v.degrees.size() == 8);
  for (const auto& d : v.degrees) {
    INFO("n = " << d.n);
    if (d.n == 7) {
      CHECK(d.verdict == proofs::Outcome::refuted);
    } else if (d.n <= 8) {  // the fixed-degree form's proofs (z3's, the Hermite certificate's) beat any argument
      CHECK(d.strength == proofs::Strength::proved);
      CHECK(d.via == "nik23.thm3_1.fixed-degree");
    } else {
      CHECK(d.strength == proofs::Strength::argued);
      CHECK(d.via == (d.n == 9 ? "" : "nik23.thm3_1.every-n"));
    }
  }
  INFO(v.reason);
  CHECK(v.reason.find("argued for n = 10 (via nik23.thm3_1.every-n)") != std::string::npos);
  CHECK(v.reason.find("every lemma of that form, and of the claims it uses, proved") != std::string::npos);

  // The same store without the proof of one lemma that the every-n form uses (conjunct 5 of
  // nik23.hb-phase.rate.every-n): no degree is argued through it.
  Scratch s("run_every_n");
  Json store = Json::parse(slurp(std::string(STABGEOM_PROOFS) + "/store.json"));
  Json kept = Json::array();
  int dropped = 0;
  for (const auto& e : store["proofs"]) {
    if (e["claim"] == "nik23.hb-phase.rate.every-n" && e["part"] == "conjunct 5") ++dropped;
    else kept.push_back(e);
  }
  CHECK(dropped > 0);
  store["proofs"] = kept;
  spit(s / "store.json", store.dump());
  std::filesystem::create_directory_symlink(std::string(STABGEOM_PROOFS) + "/claims", s / "claims");
  const proofs::Verdict without = proofs::with_forms(*thm, own, proofs::ProofStore::load(s.dir.string(), "store", "--store"));
  for (const auto& d : without.degrees) {
    INFO("n = " << d.n);
    CHECK(d.via != "nik23.thm3_1.every-n");
    if (d.n == 10) CHECK(d.strength == proofs::Strength::exact_instances);
  }

  // The claim that cites the lemmas says whether they are proved, by the run or by the store,
  // and keeps its own verdict.
  const proofs::Claim* every_n = proofs::find_claim("nik23.thm3_1.every-n");
  REQUIRE(every_n);
  REQUIRE(every_n->parts);
  REQUIRE(every_n->parts->uses == std::vector<std::string>{"nik23.hb-phase.rate.every-n"});
  proofs::Verdict mine;
  mine.id = every_n->id, mine.verdict = proofs::Outcome::confirmed, mine.strength = proofs::Strength::proved;
  auto none = [](const std::string&) -> const proofs::Verdict* { return nullptr; };
  const proofs::Verdict by_store = proofs::with_uses(*every_n->parts, mine, none, &committed);
  REQUIRE(by_store.uses.size() == 1);
  CHECK(by_store.uses[0] == proofs::Use{"nik23.hb-phase.rate.every-n", true, "reports/generated/proofs"});
  CHECK(by_store.strength == proofs::Strength::proved);
  CHECK(stabgeom::reports::verdict_text(*every_n, by_store).find(
            "\n  uses: nik23.hb-phase.rate.every-n (every part proved: by the proof store reports/generated/proofs)\n") !=
        std::string::npos);
  // The committed report's page links the used claim's page, which is there.
  const std::string page = slurp(std::string(STABGEOM_REPORTS) + "/claims/nik23.thm3_1.every-n.md");
  CHECK(page.find("\n- uses: [nik23.hb-phase.rate.every-n](nik23.hb-phase.rate.every-n.md) (every part proved: by this run)\n") !=
        std::string::npos);
  CHECK(std::filesystem::exists(std::string(STABGEOM_REPORTS) + "/claims/nik23.hb-phase.rate.every-n.md"));
  const proofs::ProofStore less = proofs::ProofStore::load(s.dir.string(), "store", "--store");
  CHECK(proofs::with_uses(*every_n->parts, mine, none, &less).uses[0] == proofs::Use{"nik23.hb-phase.rate.every-n", false, "store"});
  proofs::Verdict refuted;
  refuted.id = "nik23.hb-phase.rate.every-n", refuted.verdict = proofs::Outcome::refuted;
  auto run_refutes = [&](const std::string& id) { return id == refuted.id ? &refuted : nullptr; };
  const proofs::Verdict by_run = proofs::with_uses(*every_n->parts, mine, run_refutes, &committed);
  CHECK(by_run.uses[0] == proofs::Use{"nik23.hb-phase.rate.every-n", false, "this run"});  // the run's verdict comes first
  CHECK(by_run.verdict == proofs::Outcome::confirmed);
  CHECK(by_run.reason.find("nik23.hb-phase.rate.every-n (not every part proved by this run)") != std::string::npos);
  CHECK(proofs::with_uses(*every_n->parts, mine, none, nullptr).uses[0].by.empty());
}

TEST_CASE("a form's degree that a certificate proves reads proved in the claim, with the store or without it", "[run][store]") {
  // nik23.thm3_3.phase (n = 2 ... 9) through nik23.thm3_3.phase.fixed-degree (n = 2 ... 8): z3's
  // stored proofs at n = 2 ... 5, the Hermite certificate at n = 6 ... 8, which nothing stores.
  const proofs::Claim* phase = proofs::find_claim("nik23.thm3_3.phase");
  REQUIRE(phase);
  const proofs::Verdict own = sampled_degrees(*phase, 2, 9);
  const auto committed = proofs::ProofStore::load(STABGEOM_PROOFS, "reports/generated/proofs", "test");
  const proofs::Verdict v = proofs::with_forms(*phase, own, committed);
  REQUIRE(v.degrees.size() == 8);
  for (const auto& d : v.degrees) {
    INFO("n = " << d.n);
    if (d.n == 9) continue;  // argued through the every-n form, whose lemmas the store proves
    CHECK(d.strength == proofs::Strength::proved);
    CHECK(d.via == "nik23.thm3_3.phase.fixed-degree");
    CHECK(d.backend == (d.n <= 5 ? std::string("z3 4.8.12") : proofs::kHermiteCertificate));
  }
  CHECK_THAT(v.reason, Catch::Contains("proved for n = 6 … 8 (Hermite certificate via nik23.thm3_3.phase.fixed-degree)"));

  // A store without a proof: the certificate still proves every degree of the form (it needs
  // none), and the every-n form's lemmas, which only solvers prove, argue nothing.
  Scratch s("run_certified_forms");
  Json store = Json::parse(slurp(std::string(STABGEOM_PROOFS) + "/store.json"));
  store["proofs"] = Json::array();
  spit(s / "store.json", store.dump());
  const proofs::Verdict bare = proofs::with_forms(*phase, own, proofs::ProofStore::load(s.dir.string(), "store", "--store"));
  REQUIRE(bare.degrees.size() == 8);
  for (const auto& d : bare.degrees) {
    INFO("n = " << d.n);
    if (d.n == 9) {
      CHECK(d.strength == proofs::Strength::exact_instances);
      CHECK(d.via.empty());
    } else {
      CHECK(d.strength == proofs::Strength::proved);
      CHECK(d.via == "nik23.thm3_3.phase.fixed-degree");
      CHECK_THAT(d.backend, Catch::EndsWith("certificate"));
    }
  }
}
