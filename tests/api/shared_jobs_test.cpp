// Workers over a shared store (here SQLite; PostgreSQL in tests/scale/run.sh): a sharded
// evaluation gives the single-process result, cancellation reaches the worker, a dead worker's
// job is finished by another.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "api/test_server.hpp"
#include "service/job_kinds.hpp"
#include "service/job_runner.hpp"
#include "service/job_store.hpp"

using namespace hexaglide::service;
using nlohmann::json;

namespace {

class SharedJobs : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = hexaglide::test::fresh_temp_dir("hexaglide-shared");
    store_ = open_job_store("sqlite:" + dir_.string(), "");
  }
  void TearDown() override {
    store_.reset();
    std::filesystem::remove_all(dir_);
  }
  JobRecord submit(SharedJobRunner& runner, const std::string& kind, const json& body, const std::string& hash = "h") {
    JobRecord r;
    r.id = "job" + std::to_string(++count_);
    r.kind = kind;
    r.request_json = body.dump();
    r.input_hash = hash;
    r.created_at = utc_now_rfc3339();
    EXPECT_TRUE(runner.submit(r, nullptr));
    return r;
  }
  JobRecord wait_until_done(const std::string& id, double timeout_s = 60) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    JobRecord r;
    while (std::chrono::steady_clock::now() < end) {
      r = *store_->find(id);
      if (r.state != "queued" && r.state != "running") break;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return r;
  }
  static WorkerOptions options(int threads, double lease_s, int shard_candidates) {
    WorkerOptions o;
    o.name = "test-worker";
    o.threads = threads;
    o.lease_s = lease_s;
    o.heartbeat_s = lease_s / 5;
    o.poll_s = 0.02;
    o.shard_candidates = shard_candidates;
    return o;
  }
  static json study(int samples, double step_mm) {
    return {{"preset", "paper-prototype"},
            {"tolerances", {{"bar_length_mm", 0.2}}},
            {"workspace", {{"grid", {{"x_mm", {{"min", -30}, {"max", 30}, {"step", step_mm}}},
                                     {"y_mm", {{"min", -30}, {"max", 30}, {"step", step_mm}}},
                                     {"z_mm", {{"min", 278.256}, {"max", 278.256}}}}}}},
            {"samples_per_pose", samples},
            {"seed", 11},
            {"threads", 1}};
  }

  std::filesystem::path dir_;
  std::unique_ptr<JobStore> store_;
  int count_ = 0;
};

TEST_F(SharedJobs, AShardedEvaluationIsTheSingleProcessResult) {
  hexaglide::test::TestServer server;  // the embedded default: one process, no shards
  json geometry = server.get_json("/api/v1/presets/paper-prototype");
  if (geometry.contains("geometry")) geometry = geometry["geometry"];
  ASSERT_TRUE(geometry.contains("legs")) << geometry.dump().substr(0, 300);
  json candidates = json::array();
  for (int k = 0; k < 7; ++k) {  // bar lengths from -3 % to +3 %: different errors, a ranking to keep
    json g = geometry;
    for (json& leg : g["legs"]) leg["bar_length_mm"] = leg["bar_length_mm"].get<double>() * (0.97 + 0.01 * ((k * 3) % 7));
    candidates.push_back(k == 4 ? json{{"preset", "paper-prototype"}} : json{{"name", "c" + std::to_string(k)}, {"geometry", g}});
  }
  const json body = {{"candidates", candidates},
                     {"tolerances", {{"bar_length_mm", 0.1}, {"axis_position_mm", 0.05}}},
                     {"workspace", {{"grid", {{"x_mm", {{"min", -20}, {"max", 20}, {"step", 20}}},
                                              {"y_mm", {{"min", 0}, {"max", 0}}},
                                              {"z_mm", {{"min", 278.256}, {"max", 278.256}}}}}}},
                     {"samples_per_pose", 60},
                     {"seed", 42}};
  const auto posted = server.post("/api/v1/evaluations", body);
  ASSERT_TRUE(posted);
  ASSERT_EQ(posted->status, 202) << posted->body;
  const json single = server.wait_for_job(json::parse(posted->body)["location"]);
  ASSERT_EQ(single["state"], "succeeded") << single.dump().substr(0, 500);

  SharedJobRunner runner(*store_, 100);
  JobWorkers workers(*store_, service_job_kinds(), options(2, 10, 3));
  const JobRecord job = submit(runner, "evaluations", body, single["input_hash"]);
  const JobRecord done = wait_until_done(job.id);
  ASSERT_EQ(done.state, "succeeded") << done.error_json;
  EXPECT_EQ(done.shard_count, 3);  // 7 candidates in shards of 3
  const json sharded = json::parse(inflate_text(done.result_deflated, done.result_bytes));
  EXPECT_EQ(sharded, single["result"]);
  EXPECT_EQ(sharded.dump(), single["result"].dump());
  EXPECT_EQ(sharded["ranking"].size(), 7u);
}

TEST_F(SharedJobs, AShardedParetoSweepIsTheSingleProcessResult) {
  hexaglide::test::TestServer server;  // the embedded default: the whole optimization in one job
  const json body = {{"preset", "paper-prototype"},
                     {"workspace", {{"grid", {{"x_mm", {{"min", -30}, {"max", 30}, {"step", 30}}},
                                              {"y_mm", {{"min", -30}, {"max", 30}, {"step", 30}}},
                                              {"z_mm", {{"min", 0}, {"max", 0}}}}}}},
                     {"constraints", {{"footprint", {{"max_radius_mm", 120}}}}},
                     {"search", {{"starts", 1}, {"seed", 3}, {"max_evaluations", 300}, {"threads", 1}}},
                     {"study", {{"samples_per_pose", 10}}},
                     {"pareto", {{"footprint_radii_mm", {150, 100, 120}}, {"max_evaluations_per_point", 150}}}};
  const auto posted = server.post("/api/v1/optimizations", body);
  ASSERT_TRUE(posted);
  ASSERT_EQ(posted->status, 202) << posted->body;
  json single = server.wait_for_job(json::parse(posted->body)["location"], 120);
  ASSERT_EQ(single["state"], "succeeded") << single.dump().substr(0, 500);
  ASSERT_EQ(single["result"]["pareto"].size(), 3u);

  SharedJobRunner runner(*store_, 100);
  JobWorkers workers(*store_, service_job_kinds(), options(2, 10, 32));
  const JobRecord job = submit(runner, "optimizations", body, single["input_hash"]);
  const JobRecord done = wait_until_done(job.id, 120);
  ASSERT_EQ(done.state, "succeeded") << done.error_json;
  EXPECT_EQ(done.shard_count, 4);  // the main search, then one shard per radius
  const std::vector<JobRecord> shards = store_->shards_of(job.id);
  ASSERT_EQ(shards.size(), 4u);
  EXPECT_EQ(shards[1].kind, "optimization-shards");
  for (const JobRecord& shard : shards) EXPECT_EQ(shard.state, "succeeded") << shard.id;
  json sharded = json::parse(inflate_text(done.result_deflated, done.result_bytes));
  EXPECT_GT(sharded["pareto"][0]["evaluations"].get<long>(), 0);  // 100 mm: searched, not the optimum
  sharded.erase("wall_s");
  single["result"].erase("wall_s");
  EXPECT_EQ(sharded.dump(), single["result"].dump());
}

TEST_F(SharedJobs, CancellationReachesTheWorkerRunningTheJob) {
  SharedJobRunner runner(*store_, 100);
  JobWorkers workers(*store_, service_job_kinds(), options(1, 1, 32));
  const JobRecord job = submit(runner, "studies", study(2000, 1));
  for (int i = 0; i < 500 && store_->find(job.id)->state != "running"; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_EQ(runner.live(job.id)->state, "running");
  EXPECT_EQ(runner.cancel(job.id), JobRunner::Cancel::cancelling);
  const JobRecord done = wait_until_done(job.id, 10);
  EXPECT_EQ(done.state, "cancelled");
  EXPECT_EQ(runner.cancel(job.id), JobRunner::Cancel::not_active);
}

TEST_F(SharedJobs, ADeadWorkersJobIsFinishedByAnotherAfterItsLeaseRunsOut) {
  SharedJobRunner runner(*store_, 100);
  const JobRecord job = submit(runner, "studies", study(20, 30));
  ASSERT_TRUE(store_->claim("dead-worker", 0.3, 3));  // claimed, then never renewed: the worker died
  JobWorkers workers(*store_, service_job_kinds(), options(1, 5, 32));
  const JobRecord done = wait_until_done(job.id);
  EXPECT_EQ(done.state, "succeeded") << done.error_json;
  EXPECT_EQ(done.attempts, 2);
  // The worker counts the job once its write has returned, just after the state is visible here.
  for (int i = 0; i < 500 && workers.finished() < 1; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_EQ(workers.finished(), 1);
  EXPECT_FALSE(store_->finish_leased(job.id, "dead-worker", "succeeded", "{}", ""));  // too late: written once
}

TEST_F(SharedJobs, AStoppingWorkerGivesItsRunningJobBackAtOnce) {
  SharedJobRunner runner(*store_, 100);
  const JobRecord job = submit(runner, "studies", study(2000, 1));
  {
    JobWorkers workers(*store_, service_job_kinds(), options(1, 60, 32));  // a lease far longer than the test
    for (int i = 0; i < 500 && store_->find(job.id)->state != "running"; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_EQ(store_->find(job.id)->state, "running");
  }  // SIGTERM in `hexaglide worker` ends here too
  const JobRecord given_back = *store_->find(job.id);
  EXPECT_EQ(given_back.state, "running");  // not cancelled, not interrupted: another worker takes it
  const auto next = store_->claim("next-worker", 60, 3);
  ASSERT_TRUE(next);
  EXPECT_EQ(next->id, job.id);
  EXPECT_EQ(next->attempts, 2);
}

TEST_F(SharedJobs, TheQueueLimitAndLiveProgressComeFromTheStore) {
  SharedJobRunner runner(*store_, 2);
  submit(runner, "studies", study(20, 30));
  submit(runner, "studies", study(20, 30));
  JobRecord third;
  third.id = "third";
  third.kind = "studies";
  third.request_json = study(20, 30).dump();
  third.created_at = utc_now_rfc3339();
  EXPECT_FALSE(runner.submit(third, nullptr));  // no worker yet: two queued fill it
  EXPECT_EQ(runner.queued(), 2);
  EXPECT_EQ(runner.live("job1")->state, "queued");
  EXPECT_FALSE(runner.live("nope"));
}

}  // namespace
