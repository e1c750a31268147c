#include "core/session/sqlite_handle.h"

#include <sqlite3.h>

#include <filesystem>
#include <utility>

#include "core/session/session_error.h"

namespace needlesteer {

namespace {

// What a reader of the error should understand, beyond SQLite's own wording.
std::string explain(int code) {
    switch (code & 0xff) {
        case SQLITE_NOTADB:
            return "the file is not an SQLite database (a session was expected)";
        case SQLITE_CORRUPT:
            return "the database is corrupt or truncated";
        case SQLITE_CANTOPEN:
            return "the file cannot be opened";
        case SQLITE_FULL:
            return "the disk is full";
        case SQLITE_READONLY:
            return "the file or its folder is read-only";
        case SQLITE_BUSY:
            return "the database is locked by another process";
        default:
            return "";
    }
}

}  // namespace

SqliteDatabase::SqliteDatabase(const std::string& path, Mode mode) : path_(path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        throw SessionError(path + ": no such file");
    }
    const int flags = SQLITE_OPEN_NOMUTEX |
                      (mode == Mode::ReadOnly ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE);
    const int rc = sqlite3_open_v2(path.c_str(), &db_, flags, nullptr);
    if (rc != SQLITE_OK) {
        const std::string message = db_ ? sqlite3_errmsg(db_) : "out of memory";
        sqlite3_close(db_);
        db_ = nullptr;
        const std::string why = explain(rc);
        throw SessionError(path + ": cannot open (" + (why.empty() ? message : why) + ")");
    }
    sqlite3_extended_result_codes(db_, 1);
    // A session being recorded can be read at the same time (WAL); a short wait covers the
    // moment the writer holds a lock during a checkpoint.
    sqlite3_busy_timeout(db_, 2000);
}

SqliteDatabase::~SqliteDatabase() {
    sqlite3_close(db_);
}

void SqliteDatabase::fail(std::string_view what, int code) const {
    const std::string why = explain(code);
    std::string message = path_ + ": " + std::string(what) + " failed: ";
    message += why.empty() ? std::string(sqlite3_errmsg(db_))
                           : why + " (SQLite: " + sqlite3_errmsg(db_) + ")";
    throw SessionError(message);
}

void SqliteDatabase::exec(const std::string& sql, std::string_view what) {
    const int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, nullptr);
    if (rc != SQLITE_OK) {
        fail(what, rc);
    }
}

SqliteStatement SqliteDatabase::prepare(const std::string& sql, std::string_view what) {
    sqlite3_stmt* stmt = nullptr;
    const int rc =
        sqlite3_prepare_v2(db_, sql.c_str(), static_cast<int>(sql.size()), &stmt, nullptr);
    if (rc != SQLITE_OK) {
        sqlite3_finalize(stmt);
        fail(what, rc);
    }
    return SqliteStatement(*this, stmt, std::string(what));
}

std::int64_t SqliteDatabase::queryInteger(const std::string& sql, std::string_view what) {
    SqliteStatement statement = prepare(sql, what);
    if (!statement.step()) {
        throw SessionError(path_ + ": " + std::string(what) + " returned nothing");
    }
    return statement.columnInteger(0);
}

std::string SqliteDatabase::queryText(const std::string& sql, std::string_view what) {
    SqliteStatement statement = prepare(sql, what);
    if (!statement.step()) {
        throw SessionError(path_ + ": " + std::string(what) + " returned nothing");
    }
    return statement.columnText(0);
}

std::int64_t SqliteDatabase::lastInsertRowId() const {
    return sqlite3_last_insert_rowid(db_);
}

bool SqliteDatabase::tableExists(const std::string& table) {
    SqliteStatement statement =
        prepare("SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = ?",
                "looking for table " + table);
    statement.bind(1, table);
    return statement.step() && statement.columnInteger(0) > 0;
}

SqliteStatement::SqliteStatement(SqliteDatabase& db, sqlite3_stmt* stmt, std::string what)
    : db_(&db), stmt_(stmt), what_(std::move(what)) {}

SqliteStatement::~SqliteStatement() {
    sqlite3_finalize(stmt_);
}

SqliteStatement::SqliteStatement(SqliteStatement&& other) noexcept
    : db_(other.db_), stmt_(std::exchange(other.stmt_, nullptr)), what_(std::move(other.what_)) {}

void SqliteStatement::bind(int index, double value) {
    if (const int rc = sqlite3_bind_double(stmt_, index, value); rc != SQLITE_OK) {
        db_->fail(what_, rc);
    }
}

void SqliteStatement::bind(int index, std::int64_t value) {
    if (const int rc = sqlite3_bind_int64(stmt_, index, value); rc != SQLITE_OK) {
        db_->fail(what_, rc);
    }
}

void SqliteStatement::bind(int index, const std::string& text) {
    const int rc = sqlite3_bind_text(stmt_, index, text.data(), static_cast<int>(text.size()),
                                     SQLITE_TRANSIENT);
    if (rc != SQLITE_OK) {
        db_->fail(what_, rc);
    }
}

void SqliteStatement::bindBlob(int index, const void* data, std::size_t size) {
    // SQLITE_STATIC: the caller keeps the bytes alive until step() (the writer does).
    const int rc =
        sqlite3_bind_blob64(stmt_, index, data, static_cast<sqlite3_uint64>(size), SQLITE_STATIC);
    if (rc != SQLITE_OK) {
        db_->fail(what_, rc);
    }
}

void SqliteStatement::bindNull(int index) {
    if (const int rc = sqlite3_bind_null(stmt_, index); rc != SQLITE_OK) {
        db_->fail(what_, rc);
    }
}

bool SqliteStatement::step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) {
        return true;
    }
    if (rc == SQLITE_DONE) {
        return false;
    }
    sqlite3_reset(stmt_);
    db_->fail(what_, rc);
}

void SqliteStatement::reset() {
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
}

double SqliteStatement::columnDouble(int column) const {
    return sqlite3_column_double(stmt_, column);
}

std::int64_t SqliteStatement::columnInteger(int column) const {
    return sqlite3_column_int64(stmt_, column);
}

std::string SqliteStatement::columnText(int column) const {
    const auto* text = sqlite3_column_text(stmt_, column);
    if (text == nullptr) {
        return {};
    }
    return std::string(reinterpret_cast<const char*>(text),
                       static_cast<std::size_t>(sqlite3_column_bytes(stmt_, column)));
}

bool SqliteStatement::columnIsNull(int column) const {
    return sqlite3_column_type(stmt_, column) == SQLITE_NULL;
}

const void* SqliteStatement::columnBlob(int column) const {
    return sqlite3_column_blob(stmt_, column);
}

std::size_t SqliteStatement::columnBytes(int column) const {
    return static_cast<std::size_t>(sqlite3_column_bytes(stmt_, column));
}

}  // namespace needlesteer
