#pragma once
// A thin RAII layer over the sqlite3 C API: a connection and prepared statements.
// Every failure throws std::runtime_error naming the database file and SQLite's message.
#include <sqlite3.h>

#include <cstdint>
#include <string>

namespace rescue::experiments::sqlite {

class Database;

class Statement {
 public:
  Statement(Database& db, const char* sql);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int index, std::int64_t value);
  Statement& bind(int index, double value);
  Statement& bind(int index, const std::string& value);
  Statement& bind_null(int index);
  bool step();   // true while a row is available
  void reset();  // ready to bind and step again

  std::int64_t integer(int column) const;
  double real(int column) const;
  std::string text(int column) const;
  bool is_null(int column) const;
  int type(int column) const;  // SQLITE_INTEGER, _FLOAT, _TEXT, _BLOB or _NULL

 private:
  Database& db_;
  sqlite3_stmt* stmt_ = nullptr;
};

class Database {
 public:
  // read_only: no write to the database file (SQLite may still create its -shm beside a
  // WAL database). immutable (read only too): the file is taken as unchanging and no other
  // file is created or locked, for a database no one else has open (SQLite's immutable=1).
  enum class Mode { read_write, read_only, immutable };
  Database(const std::string& path, bool read_only);
  Database(const std::string& path, Mode mode);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  void exec(const char* sql);
  bool has_table(const char* name);
  [[noreturn]] void fail(const std::string& doing) const;
  sqlite3* handle() { return db_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  sqlite3* db_ = nullptr;
};

}  // namespace rescue::experiments::sqlite
