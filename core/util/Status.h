#pragma once
// Error values used across core. A Status is cheap to copy and crosses
// threads by value; main() maps its code to the process exit code.

#include <string>
#include <utility>
#include <optional>

namespace ib {

enum class StatusCode {
    Ok = 0,
    UsageError,   // the caller asked for something malformed
    BadInput,     // a file the user gave us is unreadable or inconsistent
    Failure,      // something went wrong while working (I/O, out of memory...)
    Cancelled,    // the user asked us to stop
};

struct Status {
    StatusCode code = StatusCode::Ok;
    std::string message; // translated, user-facing; names the file and problem

    bool ok() const { return code == StatusCode::Ok; }
    static Status success() { return {}; }
    static Status usage(std::string m) { return {StatusCode::UsageError, std::move(m)}; }
    static Status badInput(std::string m) { return {StatusCode::BadInput, std::move(m)}; }
    static Status failure(std::string m) { return {StatusCode::Failure, std::move(m)}; }
    static Status cancelled(std::string m) { return {StatusCode::Cancelled, std::move(m)}; }
};

// Exit codes of the `inbetween` command, documented in its man page.
inline int exitCodeFor(StatusCode code)
{
    switch (code) {
    case StatusCode::Ok: return 0;
    case StatusCode::UsageError: return 2;
    case StatusCode::BadInput: return 3;
    case StatusCode::Failure: return 4;
    case StatusCode::Cancelled: return 130;
    }
    return 4;
}

// A value or the reason there is none.
template <typename T>
class Result {
public:
    Result(T value) : m_value(std::move(value)) {}
    Result(Status status) : m_status(std::move(status)) {}

    bool ok() const { return m_value.has_value(); }
    const Status &status() const { return m_status; }
    T &value() { return *m_value; }
    const T &value() const { return *m_value; }
    T &operator*() { return *m_value; }
    const T &operator*() const { return *m_value; }
    T *operator->() { return &*m_value; }
    const T *operator->() const { return &*m_value; }

private:
    std::optional<T> m_value;
    Status m_status;
};

} // namespace ib
