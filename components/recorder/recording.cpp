#include "components/recorder/recording.hpp"

#include <sqlite3.h>

namespace swiftlet::recorder {

namespace {

struct Statement {
  Statement(sqlite3* db, const char* sql, const std::string& path) {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt, nullptr) != SQLITE_OK) {
      throw RecordingError(path + ": " + sqlite3_errmsg(db) + " (in: " + sql + ")");
    }
  }
  ~Statement() { sqlite3_finalize(stmt); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  sqlite3_stmt* stmt = nullptr;
};

bool has_column(sqlite3* db, const char* table, const char* column) {
  sqlite3_stmt* stmt = nullptr;
  const std::string sql = std::string("SELECT ") + column + " FROM " + table + " LIMIT 0";
  const bool ok = sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt, nullptr) == SQLITE_OK;
  sqlite3_finalize(stmt);
  return ok;
}

std::string text(sqlite3_stmt* s, int col) {
  const auto* p = sqlite3_column_text(s, col);
  return p ? reinterpret_cast<const char*>(p) : "";
}

}  // namespace

Recording::Recording(const std::string& path, Mode mode) : path_(path) {
  const int flags = mode == Mode::ReadOnly ? SQLITE_OPEN_READONLY : (SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
    const std::string err = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw RecordingError(path + ": cannot open the recording: " + err);
  }
  sqlite3_busy_timeout(db_, 5000);
  if (mode == Mode::ReadWrite) {
    exec("PRAGMA journal_mode=WAL");
    exec("PRAGMA synchronous=NORMAL");
    exec("CREATE TABLE IF NOT EXISTS topics(name TEXT PRIMARY KEY, type TEXT NOT NULL)");
    exec("CREATE TABLE IF NOT EXISTS samples(id INTEGER PRIMARY KEY, topic TEXT NOT NULL, seq INTEGER NOT NULL, "
         "stamp_ns INTEGER NOT NULL, recv_ns INTEGER NOT NULL, data BLOB NOT NULL, source_ns INTEGER NOT NULL DEFAULT 0)");
    // Recordings written before source_ns existed gain the column (0 for their samples).
    if (!has_column(db_, "samples", "source_ns")) exec("ALTER TABLE samples ADD COLUMN source_ns INTEGER NOT NULL DEFAULT 0");
    exec("CREATE INDEX IF NOT EXISTS samples_topic ON samples(topic, id)");
    exec("CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT NOT NULL)");
    exec("CREATE TABLE IF NOT EXISTS events(id INTEGER PRIMARY KEY, t_ns INTEGER NOT NULL, kind TEXT NOT NULL, "
         "detail TEXT NOT NULL)");
  }
  has_source_ = has_column(db_, "samples", "source_ns");
}

Recording::~Recording() { sqlite3_close(db_); }

void Recording::exec(const char* sql) const {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string msg = err ? err : "unknown error";
    sqlite3_free(err);
    throw RecordingError(path_ + ": " + msg + " (in: " + sql + ")");
  }
}

void Recording::add_topic(const std::string& name, const std::string& type) {
  Statement s(db_, "INSERT OR REPLACE INTO topics(name, type) VALUES(?, ?)", path_);
  sqlite3_bind_text(s.stmt, 1, name.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(s.stmt, 2, type.c_str(), -1, SQLITE_TRANSIENT);
  if (sqlite3_step(s.stmt) != SQLITE_DONE) throw RecordingError(path_ + ": " + sqlite3_errmsg(db_));
}

void Recording::append(const std::vector<RawSample>& samples) {
  if (samples.empty()) return;
  exec("BEGIN");
  {
    Statement s(db_, "INSERT INTO samples(topic, seq, stamp_ns, recv_ns, data, source_ns) VALUES(?, ?, ?, ?, ?, ?)", path_);
    // SQLITE_STATIC: the sample outlives its step, so SQLite need not copy the topic and data.
    for (const auto& r : samples) {
      sqlite3_bind_text(s.stmt, 1, r.topic.c_str(), static_cast<int>(r.topic.size()), SQLITE_STATIC);
      sqlite3_bind_int64(s.stmt, 2, static_cast<sqlite3_int64>(r.seq));
      sqlite3_bind_int64(s.stmt, 3, r.stamp_ns);
      sqlite3_bind_int64(s.stmt, 4, r.recv_ns);
      sqlite3_bind_blob(s.stmt, 5, r.data.data(), static_cast<int>(r.data.size()), SQLITE_STATIC);
      sqlite3_bind_int64(s.stmt, 6, r.source_ns);
      if (sqlite3_step(s.stmt) != SQLITE_DONE) {
        const std::string err = sqlite3_errmsg(db_);
        exec("ROLLBACK");
        throw RecordingError(path_ + ": " + err);
      }
      sqlite3_reset(s.stmt);
    }
  }
  exec("COMMIT");
}

void Recording::set_meta(const std::string& key, const std::string& value) {
  Statement s(db_, "INSERT OR REPLACE INTO meta(key, value) VALUES(?, ?)", path_);
  sqlite3_bind_text(s.stmt, 1, key.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(s.stmt, 2, value.c_str(), -1, SQLITE_TRANSIENT);
  if (sqlite3_step(s.stmt) != SQLITE_DONE) throw RecordingError(path_ + ": " + sqlite3_errmsg(db_));
}

void Recording::add_event(std::int64_t t_ns, const std::string& kind, const std::string& detail) {
  Statement s(db_, "INSERT INTO events(t_ns, kind, detail) VALUES(?, ?, ?)", path_);
  sqlite3_bind_int64(s.stmt, 1, t_ns);
  sqlite3_bind_text(s.stmt, 2, kind.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(s.stmt, 3, detail.c_str(), -1, SQLITE_TRANSIENT);
  if (sqlite3_step(s.stmt) != SQLITE_DONE) throw RecordingError(path_ + ": " + sqlite3_errmsg(db_));
}

std::map<std::string, std::string> Recording::topics() const {
  std::map<std::string, std::string> out;
  Statement s(db_, "SELECT name, type FROM topics", path_);
  while (sqlite3_step(s.stmt) == SQLITE_ROW) out[text(s.stmt, 0)] = text(s.stmt, 1);
  return out;
}

std::map<std::string, std::string> Recording::meta() const {
  std::map<std::string, std::string> out;
  Statement s(db_, "SELECT key, value FROM meta", path_);
  while (sqlite3_step(s.stmt) == SQLITE_ROW) out[text(s.stmt, 0)] = text(s.stmt, 1);
  return out;
}

std::vector<Recording::Event> Recording::events() const {
  std::vector<Event> out;
  Statement s(db_, "SELECT t_ns, kind, detail FROM events ORDER BY id", path_);
  while (sqlite3_step(s.stmt) == SQLITE_ROW) out.push_back({sqlite3_column_int64(s.stmt, 0), text(s.stmt, 1), text(s.stmt, 2)});
  return out;
}

void Recording::for_each(const std::string& topic, const std::function<void(const RawSample&)>& f) const {
  const char* sql = has_source_
                        ? "SELECT seq, stamp_ns, recv_ns, data, source_ns FROM samples WHERE topic = ? ORDER BY id"
                        : "SELECT seq, stamp_ns, recv_ns, data, 0 FROM samples WHERE topic = ? ORDER BY id";
  Statement s(db_, sql, path_);
  sqlite3_bind_text(s.stmt, 1, topic.c_str(), -1, SQLITE_TRANSIENT);
  RawSample r;
  r.topic = topic;
  while (sqlite3_step(s.stmt) == SQLITE_ROW) {
    r.seq = static_cast<std::uint64_t>(sqlite3_column_int64(s.stmt, 0));
    r.stamp_ns = sqlite3_column_int64(s.stmt, 1);
    r.recv_ns = sqlite3_column_int64(s.stmt, 2);
    const auto* p = static_cast<const unsigned char*>(sqlite3_column_blob(s.stmt, 3));
    r.data.assign(p, p + sqlite3_column_bytes(s.stmt, 3));
    r.source_ns = sqlite3_column_int64(s.stmt, 4);
    f(r);
  }
}

std::uint64_t Recording::count(const std::string& topic) const {
  Statement s(db_, "SELECT COUNT(*) FROM samples WHERE topic = ?", path_);
  sqlite3_bind_text(s.stmt, 1, topic.c_str(), -1, SQLITE_TRANSIENT);
  return sqlite3_step(s.stmt) == SQLITE_ROW ? static_cast<std::uint64_t>(sqlite3_column_int64(s.stmt, 0)) : 0;
}

}  // namespace swiftlet::recorder
