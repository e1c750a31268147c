#pragma once

#include <cstdint>
#include <string>
#include <string_view>

struct sqlite3;
struct sqlite3_stmt;

// Thin RAII over the SQLite C API for the session format: one connection, prepared
// statements, and every failure turned into a SessionError that names the file and the
// operation. Not thread-safe: one thread per connection, as the recorder and reader use it.
namespace needlesteer {

class SqliteStatement;

class SqliteDatabase {
  public:
    enum class Mode { ReadOnly, ReadWrite };

    // Opens an existing file `path` (an empty file is an empty database). ReadOnly never
    // changes it.
    SqliteDatabase(const std::string& path, Mode mode);
    ~SqliteDatabase();
    SqliteDatabase(const SqliteDatabase&) = delete;
    SqliteDatabase& operator=(const SqliteDatabase&) = delete;

    // Runs one or more statements without results. Throws SessionError.
    void exec(const std::string& sql, std::string_view what);
    SqliteStatement prepare(const std::string& sql, std::string_view what);

    // A single integer or text value from a query such as a PRAGMA; throws when the query
    // returns no row.
    std::int64_t queryInteger(const std::string& sql, std::string_view what);
    std::string queryText(const std::string& sql, std::string_view what);
    bool tableExists(const std::string& table);
    std::int64_t lastInsertRowId() const;

    const std::string& path() const { return path_; }
    sqlite3* handle() const { return db_; }

    // The error text for the last failure on this connection, prefixed with the file.
    [[noreturn]] void fail(std::string_view what, int code) const;

  private:
    std::string path_;
    sqlite3* db_ = nullptr;
};

class SqliteStatement {
  public:
    SqliteStatement(SqliteDatabase& db, sqlite3_stmt* stmt, std::string what);
    ~SqliteStatement();
    SqliteStatement(SqliteStatement&& other) noexcept;
    SqliteStatement& operator=(SqliteStatement&&) = delete;
    SqliteStatement(const SqliteStatement&) = delete;
    SqliteStatement& operator=(const SqliteStatement&) = delete;

    // Parameters are 1-based, as in SQLite.
    void bind(int index, double value);
    void bind(int index, std::int64_t value);
    void bind(int index, const std::string& text);
    void bindBlob(int index, const void* data, std::size_t size);
    void bindNull(int index);

    // Advances; true while a row is available, false when done. Throws on an error (a
    // corrupt page shows up here).
    bool step();
    // Ready for another run with new bindings.
    void reset();

    // Columns are 0-based, as in SQLite.
    double columnDouble(int column) const;
    std::int64_t columnInteger(int column) const;
    std::string columnText(int column) const;
    bool columnIsNull(int column) const;
    const void* columnBlob(int column) const;
    std::size_t columnBytes(int column) const;

  private:
    SqliteDatabase* db_;
    sqlite3_stmt* stmt_;
    std::string what_;
};

}  // namespace needlesteer
