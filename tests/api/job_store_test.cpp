// The job-store interface, against every store: SQLite always; PostgreSQL too when
// HEXAGLIDE_TEST_POSTGRES_URI names a scratch database (tests/scale/run.sh sets it).
#include <gtest/gtest.h>
#include <libpq-fe.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <thread>

#include "api/test_server.hpp"
#include "service/job_store.hpp"

using namespace hexaglide::service;

namespace {

std::vector<std::string> store_names() {
  std::vector<std::string> names = {"sqlite"};
  if (const char* uri = std::getenv("HEXAGLIDE_TEST_POSTGRES_URI"); uri && *uri) names.push_back("postgresql");
  return names;
}

class JobStoreTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (GetParam() == "sqlite") {
      dir_ = hexaglide::test::fresh_temp_dir("hexaglide-store");
      spec_ = "sqlite:" + dir_.string();
    } else {
      spec_ = std::getenv("HEXAGLIDE_TEST_POSTGRES_URI");
      store_ = open_job_store(spec_, "");  // creates the table
      PGconn* c = PQconnectdb(spec_.c_str());
      ASSERT_EQ(PQstatus(c), CONNECTION_OK) << PQerrorMessage(c);
      PQclear(PQexec(c, "DELETE FROM jobs"));  // a scratch database: each test starts empty
      PQfinish(c);
    }
    if (!store_) store_ = open_job_store(spec_, "");
  }
  void TearDown() override {
    store_.reset();
    if (!dir_.empty()) std::filesystem::remove_all(dir_);
  }
  std::unique_ptr<JobStore> another_connection() { return open_job_store(spec_, ""); }

  static JobRecord record(const std::string& id, const std::string& owner = "alice", const std::string& kind = "studies") {
    JobRecord r;
    r.id = id;
    r.kind = kind;
    r.state = "queued";
    r.request_json = "{\"n\":1}";
    r.input_hash = "h-" + id;
    r.seed = 18446744073709551615ull;  // the largest seed survives the signed column
    r.owner = owner;
    r.created_at = utc_now_rfc3339();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));  // distinct created_at: claims are oldest first
    return r;
  }

  std::filesystem::path dir_;
  std::string spec_;
  std::unique_ptr<JobStore> store_;
};

TEST_P(JobStoreTest, RecordsAreKeptPerOwnerWithCompressedResults) {
  store_->insert(record("a1"));
  store_->insert(record("a1"));  // a retried insert changes nothing
  store_->insert(record("b1", "bob"));
  const auto a = store_->get("a1", "studies");
  ASSERT_TRUE(a);
  EXPECT_EQ(a->state, "queued");
  EXPECT_EQ(a->owner, "alice");
  EXPECT_EQ(a->seed, 18446744073709551615ull);
  EXPECT_FALSE(store_->get("a1", "maps"));
  EXPECT_EQ(store_->list("studies", "alice", 10).size(), 1u);
  EXPECT_EQ(store_->list("studies", "bob", 10).at(0).id, "b1");
  EXPECT_TRUE(store_->list("studies", "eve", 10).empty());
  const std::string result(100000, 'x');
  store_->finish("a1", "succeeded", result, "");
  const auto done = store_->get("a1", "studies");
  EXPECT_EQ(done->state, "succeeded");
  EXPECT_EQ(done->result_bytes, result.size());
  EXPECT_LT(done->result_deflated.size(), 2000u);
  EXPECT_EQ(inflate_text(done->result_deflated, done->result_bytes), result);
  EXPECT_EQ(store_->find("b1")->kind, "studies");
  EXPECT_EQ(store_->count_queued(), 1);
}

TEST_P(JobStoreTest, ClaimsTakeTheOldestJobOnceAndOnlyTheHolderFinishesIt) {
  store_->insert(record("j1"));
  store_->insert(record("j2"));
  const auto first = store_->claim("w1", 30, 3);
  const auto second = store_->claim("w2", 30, 3);
  ASSERT_TRUE(first && second);
  EXPECT_EQ(first->id, "j1");
  EXPECT_EQ(second->id, "j2");
  EXPECT_EQ(first->state, "running");
  EXPECT_EQ(first->attempts, 1);
  EXPECT_FALSE(store_->claim("w3", 30, 3));
  EXPECT_EQ(store_->count_queued(), 0);
  EXPECT_TRUE(store_->renew("j1", "w1", 30, R"({"fraction":0.5,"stage":"half"})").held);
  EXPECT_FALSE(store_->renew("j1", "w2", 30, "{}").held);
  EXPECT_EQ(store_->find("j1")->progress_json, R"({"fraction":0.5,"stage":"half"})");
  EXPECT_FALSE(store_->finish_leased("j1", "w2", "succeeded", "{}", ""));
  EXPECT_TRUE(store_->finish_leased("j1", "w1", "succeeded", "{\"r\":1}", ""));
  EXPECT_FALSE(store_->finish_leased("j1", "w1", "succeeded", "{\"r\":2}", ""));  // once only
  const auto j1 = store_->find("j1");
  EXPECT_EQ(j1->state, "succeeded");
  EXPECT_EQ(inflate_text(j1->result_deflated, j1->result_bytes), "{\"r\":1}");
  EXPECT_TRUE(j1->lease_owner.empty());
}

TEST_P(JobStoreTest, AnExpiredLeaseIsClaimedAgainThenTheJobFailsWithTheReason) {
  store_->insert(record("j"));
  ASSERT_TRUE(store_->claim("w1", 0.05, 2));
  EXPECT_FALSE(store_->claim("w2", 0.05, 2));  // still held
  std::this_thread::sleep_for(std::chrono::milliseconds(120));
  const auto again = store_->claim("w2", 0.05, 2);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->id, "j");
  EXPECT_EQ(again->attempts, 2);
  EXPECT_EQ(again->lease_owner, "w2");
  EXPECT_FALSE(store_->renew("j", "w1", 30, "{}").held);  // the first worker learns it lost the job
  EXPECT_FALSE(store_->finish_leased("j", "w1", "succeeded", "{}", ""));
  std::this_thread::sleep_for(std::chrono::milliseconds(120));
  EXPECT_FALSE(store_->claim("w3", 0.05, 2));
  const auto failed = store_->find("j");
  EXPECT_EQ(failed->state, "failed");
  EXPECT_NE(failed->error_json.find("lease expired 2 times"), std::string::npos) << failed->error_json;
  EXPECT_NE(failed->error_json.find("w2"), std::string::npos);
}

TEST_P(JobStoreTest, CancellationEndsAQueuedJobAndFlagsARunningOneForItsWorker) {
  store_->insert(record("q"));
  EXPECT_EQ(store_->request_cancel("q"), CancelRequest::cancelled);
  EXPECT_EQ(store_->find("q")->state, "cancelled");
  EXPECT_EQ(store_->request_cancel("q"), CancelRequest::not_active);
  EXPECT_EQ(store_->request_cancel("nope"), CancelRequest::not_active);
  store_->insert(record("r"));
  ASSERT_TRUE(store_->claim("w1", 30, 3));
  EXPECT_FALSE(store_->renew("r", "w1", 30, "{}").cancel_requested);
  auto other = another_connection();  // the API replica's connection
  EXPECT_EQ(other->request_cancel("r"), CancelRequest::cancelling);
  EXPECT_TRUE(store_->renew("r", "w1", 30, "{}").cancel_requested);
  EXPECT_TRUE(store_->finish_leased("r", "w1", "cancelled", "", ""));
  EXPECT_EQ(other->find("r")->state, "cancelled");
}

TEST_P(JobStoreTest, ShardsRunApartAndTheLastOneQueuesTheParentForAssembly) {
  store_->insert(record("p", "alice", "evaluations"));
  ASSERT_TRUE(store_->claim("w1", 30, 3));
  std::vector<JobRecord> shards;
  for (int k = 0; k < 3; ++k) {
    JobRecord s = record("p-" + std::to_string(k), "alice", "evaluation-shards");
    s.parent_id = "p";
    s.shard_index = k;
    shards.push_back(s);
  }
  EXPECT_FALSE(store_->split("p", "w2", shards));  // not its job
  ASSERT_TRUE(store_->split("p", "w1", shards));
  EXPECT_EQ(store_->find("p")->state, "running");
  EXPECT_EQ(store_->find("p")->shard_count, 3);
  EXPECT_EQ(store_->count_queued(), 0);  // shards are not top-level jobs
  std::map<std::string, std::string> holder;
  for (const char* w : {"w1", "w2", "w3"}) {
    const auto s = store_->claim(w, 30, 3);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->parent_id, "p");
    holder[s->id] = w;
  }
  EXPECT_FALSE(store_->claim("w4", 30, 3));  // the waiting parent is held by nobody, claimed by nobody
  for (const char* id : {"p-2", "p-0"}) ASSERT_TRUE(store_->finish_leased(id, holder[id], "succeeded", id, ""));
  EXPECT_EQ(store_->find("p")->state, "running");
  EXPECT_NE(store_->find("p")->progress_json.find("2 of 3 shards done"), std::string::npos);
  ASSERT_TRUE(store_->finish_leased("p-1", holder["p-1"], "succeeded", "p-1", ""));
  const auto parent = store_->claim("w5", 30, 3);
  ASSERT_TRUE(parent);
  EXPECT_EQ(parent->id, "p");
  EXPECT_EQ(parent->shard_count, 3);
  const auto parts = store_->shards_of("p");
  ASSERT_EQ(parts.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(parts[k].shard_index, k);
    EXPECT_EQ(inflate_text(parts[k].result_deflated, parts[k].result_bytes), "p-" + std::to_string(k));
  }
}

// A sweep's main search is done by the worker that splits the job: its shard 0 is stored as
// succeeded with its result, and only the others are claimed.
TEST_P(JobStoreTest, AShardGivenAsSucceededIsStoredWithItsResultAndCountedDone) {
  store_->insert(record("p", "alice", "optimizations"));
  ASSERT_TRUE(store_->claim("w1", 30, 3));
  std::vector<JobRecord> shards;
  for (int k = 0; k < 2; ++k) {
    JobRecord s = record("p-" + std::to_string(k), "alice", "optimization-shards");
    s.parent_id = "p";
    s.shard_index = k;
    if (k == 0) {
      s.state = "succeeded";
      s.result_json = "{\"main\":true}";
    }
    shards.push_back(s);
  }
  ASSERT_TRUE(store_->split("p", "w1", shards));
  EXPECT_EQ(store_->find("p-0")->state, "succeeded");
  EXPECT_NE(store_->find("p")->progress_json.find("1 of 2 shards done"), std::string::npos);
  const auto s = store_->claim("w2", 30, 3);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->id, "p-1");
  EXPECT_FALSE(store_->claim("w3", 30, 3));
  ASSERT_TRUE(store_->finish_leased("p-1", "w2", "succeeded", "{\"point\":1}", ""));
  const auto parent = store_->claim("w3", 30, 3);  // both done: queued for assembly
  ASSERT_TRUE(parent);
  EXPECT_EQ(parent->id, "p");
  const auto parts = store_->shards_of("p");
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(inflate_text(parts[0].result_deflated, parts[0].result_bytes), "{\"main\":true}");
  EXPECT_EQ(inflate_text(parts[1].result_deflated, parts[1].result_bytes), "{\"point\":1}");
}

TEST_P(JobStoreTest, AFailedShardFailsItsParentAndCancelsTheOthers) {
  store_->insert(record("p", "alice", "evaluations"));
  ASSERT_TRUE(store_->claim("w1", 30, 3));
  std::vector<JobRecord> shards;
  for (int k = 0; k < 3; ++k) {
    JobRecord s = record("p-" + std::to_string(k), "alice", "evaluation-shards");
    s.parent_id = "p";
    s.shard_index = k;
    shards.push_back(s);
  }
  ASSERT_TRUE(store_->split("p", "w1", shards));
  const auto a = store_->claim("w1", 30, 3);
  const auto b = store_->claim("w2", 30, 3);
  ASSERT_TRUE(a && b);
  ASSERT_TRUE(store_->finish_leased(a->id, "w1", "failed", "", R"({"title":"Invalid input"})"));
  const auto parent = store_->find("p");
  EXPECT_EQ(parent->state, "failed");
  EXPECT_EQ(parent->error_json, R"({"title":"Invalid input"})");
  EXPECT_EQ(store_->find("p-2")->state, "cancelled");
  EXPECT_TRUE(store_->renew(b->id, "w2", 30, "{}").cancel_requested);
}

TEST_P(JobStoreTest, ConcurrentWorkersNeverClaimTheSameJob) {
  constexpr int kJobs = 60;
  for (int k = 0; k < kJobs; ++k) store_->insert(record("c" + std::to_string(k)));
  std::mutex mutex;
  std::multiset<std::string> claimed;
  std::vector<std::thread> workers;
  for (int w = 0; w < 4; ++w) {
    workers.emplace_back([&, w] {
      auto store = another_connection();
      const std::string name = "w" + std::to_string(w);
      while (const auto job = store->claim(name, 30, 3)) {
        {
          std::lock_guard<std::mutex> lock(mutex);
          claimed.insert(job->id);
        }
        EXPECT_TRUE(store->finish_leased(job->id, name, "succeeded", "{}", ""));
      }
    });
  }
  for (auto& t : workers) t.join();
  EXPECT_EQ(claimed.size(), static_cast<size_t>(kJobs));
  EXPECT_EQ(std::set<std::string>(claimed.begin(), claimed.end()).size(), static_cast<size_t>(kJobs));
  for (int k = 0; k < kJobs; ++k) EXPECT_EQ(store_->find("c" + std::to_string(k))->state, "succeeded");
}

TEST_P(JobStoreTest, MarkInterruptedEndsEveryUnfinishedJob) {
  store_->insert(record("q"));
  store_->insert(record("r"));
  store_->insert(record("s"));
  ASSERT_TRUE(store_->claim("w", 30, 3));
  store_->finish("s", "succeeded", "{}", "");
  EXPECT_EQ(store_->mark_interrupted(), 2);
  EXPECT_EQ(store_->find("q")->state, "interrupted");
  EXPECT_EQ(store_->find("s")->state, "succeeded");
}

INSTANTIATE_TEST_SUITE_P(Stores, JobStoreTest, ::testing::ValuesIn(store_names()),
                         [](const auto& info) { return info.param; });

TEST(JobStoreSpec, UnknownSchemesAreRefusedWithTheChoices) {
  try {
    open_job_store("mysql://x", "");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("postgresql://"), std::string::npos);
  }
  EXPECT_TRUE(job_store_is_shared("postgresql://u@h/d"));
  EXPECT_TRUE(job_store_is_shared("postgres://u@h/d"));
  EXPECT_FALSE(job_store_is_shared(""));
  EXPECT_FALSE(job_store_is_shared("sqlite"));
}

}  // namespace
