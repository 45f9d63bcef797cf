// A thin RAII layer over the SQLite C API: one connection, prepared statements, transactions.
// Errors become std::runtime_error with SQLite's message; nothing here knows about jobs.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

struct sqlite3;
struct sqlite3_stmt;

namespace slopesph::service {

// Another connection (another process, or an operator's `sqlite3` shell) held the lock for longer
// than the busy timeout: the store is there but cannot be written now; retry later.
class DatabaseBusy : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  // Parameters are numbered from 1, as in SQLite.
  Statement& bind(int index, std::int64_t value);
  Statement& bind(int index, double value);
  Statement& bind(int index, const std::string& value);
  Statement& bind(int index, const std::optional<std::string>& value);
  Statement& bind_null(int index);

  // Advances to the next row; false when done.
  bool step();
  // Runs a statement that returns no rows.
  void run();
  // Makes the statement ready to step again from the start (its bindings are kept).
  void reset();

  bool is_null(int column) const;
  std::int64_t integer(int column) const;
  double real(int column) const;
  std::string text(int column) const;  // "" for NULL

 private:
  sqlite3* db_;
  sqlite3_stmt* statement_ = nullptr;
};

class Database {
 public:
  // Opens (creating if needed) with WAL, a busy timeout, foreign keys and full fsync on commit.
  explicit Database(const std::filesystem::path& path);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  void execute(const std::string& sql);
  Statement prepare(const std::string& sql) { return Statement(db_, sql); }

  // A statement compiled once per connection and reused (for the hot queries: a status poll),
  // reset when the use ends so that it holds no read snapshot open. One user at a time: the
  // caller holds the lock that serialises this connection.
  class Reused {
   public:
    explicit Reused(Statement& statement) : statement_(statement) {}
    ~Reused() { statement_.reset(); }
    Reused(const Reused&) = delete;
    Reused& operator=(const Reused&) = delete;
    Statement* operator->() const { return &statement_; }
    Statement& operator*() const { return statement_; }

   private:
    Statement& statement_;
  };
  Reused reuse(const std::string& sql);
  int changes() const;

 private:
  sqlite3* db_ = nullptr;
  std::map<std::string, std::unique_ptr<Statement>> reused_;  // before db_ closes: see ~Database
};

// BEGIN IMMEDIATE takes the write lock up front, so a transaction never fails half-way with
// SQLITE_BUSY on its first write; the destructor rolls back unless commit() ran.
class WriteTransaction {
 public:
  explicit WriteTransaction(Database& db);
  ~WriteTransaction();
  WriteTransaction(const WriteTransaction&) = delete;
  WriteTransaction& operator=(const WriteTransaction&) = delete;
  void commit();

 private:
  Database& db_;
  bool done_ = false;
};

}  // namespace slopesph::service
