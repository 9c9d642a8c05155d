#pragma once
// Result<T>: the value of a fallible call in core, or the reason it failed in plain words.
// Core never throws for bad data; it returns a Result whose error() the GUI shows as it is
// (the message is written for a person) or wraps in a translated sentence.
// Reading the value of a failed Result is a programming error: the accessors assert (debug builds).

#include <QString>
#include <QtGlobal>
#include <optional>
#include <utility>

namespace ts {

struct Error
{
    QString message;
};

inline Error fail(QString message)
{
    return Error{std::move(message)};
}

template <typename T> class [[nodiscard]] Result
{
public:
    Result(T value) : m_value(std::move(value)) {}
    Result(Error error) : m_error(std::move(error.message)) {}

    bool ok() const { return m_value.has_value(); }
    explicit operator bool() const { return ok(); }
    const T& value() const&
    {
        Q_ASSERT(ok());
        return *m_value;
    }
    T& value() &
    {
        Q_ASSERT(ok());
        return *m_value;
    }
    T&& value() &&
    {
        Q_ASSERT(ok());
        return std::move(*m_value);
    }
    const T& operator*() const
    {
        Q_ASSERT(ok());
        return *m_value;
    }
    T& operator*()
    {
        Q_ASSERT(ok());
        return *m_value;
    }
    const T* operator->() const
    {
        Q_ASSERT(ok());
        return &*m_value;
    }
    T* operator->()
    {
        Q_ASSERT(ok());
        return &*m_value;
    }
    const QString& error() const { return m_error; }

private:
    std::optional<T> m_value;
    QString m_error;
};

template <> class [[nodiscard]] Result<void>
{
public:
    Result() = default;
    Result(Error error) : m_ok(false), m_error(std::move(error.message)) {}

    bool ok() const { return m_ok; }
    explicit operator bool() const { return m_ok; }
    const QString& error() const { return m_error; }

private:
    bool m_ok = true;
    QString m_error;
};

using Status = Result<void>;

} // namespace ts
