// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Template members of TokenStream and Dictionary (included at the end of Dictionary.hpp).

#include <limits>
#include <type_traits>

namespace era {

template <class F>
void TokenStream::readList(F&& readItem) {
    // Optional type prefix: List<scalar>, List<vector>, ...
    if (!atEnd() && peek().kind == Token::Kind::Word && peek().text.rfind("List<", 0) == 0) ++pos_;
    if (atEnd()) fail("Wrong token type - expected a list '(' ... ')', found end of entry");
    long long count = -1;
    if (peek().kind == Token::Kind::Integer) {
        count = next().integer;
        if (count < 0) fail("A list cannot have a negative size " + std::to_string(count));
        if (atEnd()) fail("Wrong token type - expected '(' or '{' after the list size, found end of entry");
        if (peek().isPunctuation('{')) {
            // N{value}: N copies of one value
            ++pos_;
            const std::size_t itemStart = pos_;
            if (count == 0) {
                skipItem();
            } else {
                for (long long i = 0; i < count; ++i) {
                    pos_ = itemStart;
                    readItem();
                }
            }
            readPunctuation('}');
            return;
        }
    }
    readPunctuation('(');
    long long n = 0;
    while (true) {
        if (atEnd()) fail("Missing ')' at the end of a list");
        if (peek().isPunctuation(')')) break;
        readItem();
        ++n;
    }
    const Token& close = next();
    if (count >= 0 && n != count)
        throw Error(str() << "List announces " << count << " elements but holds " << n
                          << " (list closed on line " << close.line << ")",
                    SourceLocation{where_.file, close.line, 0, where_.entryPath});
}

namespace detail {

template <class T>
struct IsStdVector : std::false_type {};
template <class T, class A>
struct IsStdVector<std::vector<T, A>> : std::true_type {};

/// One value of type T from a token stream (the parsers behind Dictionary::get<T>).
template <class T>
T readValue(TokenStream& ts) {
    if constexpr (std::is_same_v<T, bool>) {
        return ts.readSwitch();
    } else if constexpr (std::is_floating_point_v<T>) {
        return static_cast<T>(ts.readScalar(Dimensions::none()));
    } else if constexpr (std::is_integral_v<T>) {
        const SourceLocation at = ts.atEnd() ? ts.where() : ts.whereToken();
        const long long v = ts.readInteger();
        if (v < static_cast<long long>(std::numeric_limits<T>::min()) ||
            v > static_cast<long long>(std::numeric_limits<T>::max()))
            throw Error(str() << "Integer " << v << " is out of range for this entry", at);
        return static_cast<T>(v);
    } else if constexpr (std::is_same_v<T, std::string>) {
        return ts.readString();
    } else if constexpr (std::is_same_v<T, Vector3>) {
        return ts.readVector(Dimensions::none());
    } else if constexpr (std::is_same_v<T, Unit>) {
        auto u = ts.readUnitIfPresent();
        if (!u) ts.fail("Wrong token type - expected a unit in brackets, found " + ts.peek().describe());
        return *u;
    } else if constexpr (IsStdVector<T>::value) {
        using V = typename T::value_type;
        T out;
        ts.readList([&] { out.push_back(readValue<V>(ts)); });
        return out;
    } else {
        static_assert(sizeof(T) == 0, "Dictionary::get<T>: unsupported type");
    }
}

}  // namespace detail

template <class T>
T Dictionary::get(const std::string& key) const {
    TokenStream ts = stream(key);
    T value = detail::readValue<T>(ts);
    ts.checkEnd();
    return value;
}

template <class T>
T Dictionary::getOrDefault(const std::string& key, const T& deflt) const {
    if (!found(key)) return deflt;
    return get<T>(key);
}

template <class T>
bool Dictionary::readIfPresent(const std::string& key, T& value) const {
    if (!found(key)) return false;
    value = get<T>(key);
    return true;
}

}  // namespace era
