// Lookups in the name tables of vppsim's enums: one constexpr array of
// {value, name} pairs per enum (Phase, ModelType, Integrator,
// SettlingSignal, ...), read by these functions so that each table is
// the only place its names are written.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace vppsim {

template <class E, std::size_t N>
using NameTable = std::pair<E, const char*>[N];

// The name of value, "?" for a value the table lacks.
template <class E, std::size_t N>
const char* nameIn(const NameTable<E, N>& table, E value) {
  for (const auto& [e, name] : table)
    if (e == value) return name;
  return "?";
}

template <class E, std::size_t N>
std::optional<E> valueIn(const NameTable<E, N>& table, const std::string& name) {
  for (const auto& [e, known] : table)
    if (name == known) return e;
  return std::nullopt;
}

// Every name, in table order.
template <class E, std::size_t N>
std::vector<std::string> namesIn(const NameTable<E, N>& table) {
  std::vector<std::string> names;
  for (const auto& entry : table) names.emplace_back(entry.second);
  return names;
}

// Every value, in table order.
template <class E, std::size_t N>
std::vector<E> valuesIn(const NameTable<E, N>& table) {
  std::vector<E> values;
  for (const auto& entry : table) values.push_back(entry.first);
  return values;
}

}  // namespace vppsim
