// Parameters declared once, by the component that owns them.
//
// A component's parameters are a plain struct whose member initialisers are the
// defaults. Its params::Table lists, once, each YAML key with the member it sets,
// its range and its documentation; the schema (validation, `file:line` errors,
// docs/scenario.md, `swarmsim schema --json`), the YAML binding and the range
// check of values built in C++ all derive from that one declaration:
//
//   struct HeartbeatParams {
//     double altitude_m = 20.0;               // climb to this altitude
//     TimeNs period_ns = 200 * kNsPerMs;      // broadcast period
//   };
//   const params::Table<HeartbeatParams>& HeartbeatTable() {
//     static const auto table = params::Table<HeartbeatParams>()
//         .Number("takeoff_altitude_m", &HeartbeatParams::altitude_m, 1, 500, "altitude ...")
//         .Duration("period_ms", &HeartbeatParams::period_ns, params::TimeUnit::kMillis,
//                   1, 60000, "heartbeat broadcast period");
//     return table;
//   }
//   HeartbeatParams p = HeartbeatTable().Bind(resolved_node);
//
// A member is a pointer to a member of T, or an accessor (a callable T& -> M&) for a
// member nested deeper, as Inside() makes them:
//
//   const auto autopilot = params::Inside(&EngineConfig::autopilot);
//   table.Number("max_mps", autopilot(&AutopilotParams::max_mps), ...);  // c.autopilot.max_mps
//
// Durations are TimeNs members written in the key's unit (`_s`, `_ms`, `_us`);
// angles stay in the unit of their key (`_deg`) and models convert (angles.h).
#pragma once

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <concepts>
#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "swarmsim/core/enum_table.h"
#include "swarmsim/core/schema.h"
#include "swarmsim/core/time.h"
#include "swarmsim/core/vec.h"

namespace swarmsim::params {

/// The unit a duration key is written in.
enum class TimeUnit { kSeconds, kMillis, kMicros };

/// Nanoseconds in one `unit` (1e9 for seconds).
double NsPer(TimeUnit unit);

namespace detail {
// `value`, then its member `first`, then that one's member `rest[0]`, ...
template <class V>
V& Follow(V& value) {
  return value;
}
template <class V, class First, class... Rest>
auto& Follow(V& value, First first, Rest... rest) {
  return Follow(value.*first, rest...);
}
}  // namespace detail

/// For keys that stand flat in T's map but set members of a struct nested in T: the
/// accessor maker of the struct reached from T through the member pointers `first`, `rest`...
/// `Inside(&T::plan, &Plan::detector)(&Detector::safety_m)` is the accessor of
/// `t.plan.detector.safety_m`.
template <class T, class First, class... Rest>
auto Inside(First T::*first, Rest... rest) {
  return [=](auto member) {
    return
        [=](T& value) -> decltype(auto) { return detail::Follow(value, first, rest..., member); };
  };
}

/// The declaration of struct T's parameters. Copyable; build it once (a function-local
/// static) and share it.
template <class T>
class Table {
 public:
  Table() : schema_(std::make_shared<Schema>()) {}
  /// A copy has its own schema (adding to one never changes the other).
  Table(const Table& other) : schema_(std::make_shared<Schema>(*other.schema_)), ops_(other.ops_) {}
  Table& operator=(const Table& other) {
    if (this == &other) return *this;
    schema_ = std::make_shared<Schema>(*other.schema_);
    ops_ = other.ops_;
    return *this;
  }

  /// A double member in [min, max].
  template <class Member = double T::*>
  Table& Number(std::string key, Member member, double min, double max, std::string doc) {
    Field f = MakeField(std::move(key), Kind::kDouble, std::move(doc));
    f.min = min;
    f.max = max;
    return Add(
        std::move(f), member, [](const YAML::Node& n) { return n.as<double>(); },
        [](double v) { return YAML::Node(ShortestText(v)); },
        [min, max](double v) { return v >= min && v <= max; });
  }

  /// An integer member in [min, max].
  template <class Member>
  Table& Integer(std::string key, Member member, double min, double max, std::string doc) {
    using I = MemberType<Member>;
    static_assert(std::is_integral_v<I>, "Integer() needs an integer member");
    Field f = MakeField(std::move(key), Kind::kInt, std::move(doc));
    f.min = min;
    f.max = max;
    return Add(
        std::move(f), member, [](const YAML::Node& n) { return static_cast<I>(n.as<long long>()); },
        [](I v) { return YAML::Node(static_cast<long long>(v)); },
        [min, max](I v) { return static_cast<double>(v) >= min && static_cast<double>(v) <= max; });
  }

  /// A bool member.
  template <class Member = bool T::*>
  Table& Flag(std::string key, Member member, std::string doc) {
    return Add(
        MakeField(std::move(key), Kind::kBool, std::move(doc)), member,
        [](const YAML::Node& n) { return n.as<bool>(); }, [](bool v) { return YAML::Node(v); },
        [](bool) { return true; });
  }

  /// A free-text member.
  template <class Member = std::string T::*>
  Table& Text(std::string key, Member member, std::string doc) {
    return AddString(MakeField(std::move(key), Kind::kString, std::move(doc)), member);
  }

  /// A file path member: "" or an existing file, relative to the input's folder, bound
  /// as an absolute path.
  template <class Member = std::string T::*>
  Table& File(std::string key, Member member, std::string doc) {
    return AddString(MakeField(std::move(key), Kind::kPath, std::move(doc)), member);
  }

  /// An enumeration member, written by its name in `names`.
  template <class E, class Member>
  Table& Choice(std::string key, Member member, const EnumTable<E>& names, std::string doc) {
    Field f = MakeField(std::move(key), Kind::kEnum, std::move(doc));
    f.choices = names.Names();
    const EnumTable<E>* table = &names;  // enum tables are static: they outlive every Table
    return Add(
        std::move(f), member,
        [table](const YAML::Node& n) { return *table->Find(n.as<std::string>()); },
        [table](E v) { return YAML::Node(table->Name(v)); }, [](E) { return true; });
  }

  /// A Vec3 member, written [x, y, z].
  template <class Member = Vec3 T::*>
  Table& Point(std::string key, Member member, std::string doc) {
    return Add(MakeField(std::move(key), Kind::kVec3, std::move(doc)), member, DecodePoint,
               EncodePoint, [](const Vec3& v) { return v.allFinite(); });
  }

  /// A list-of-points member, written [[x, y, z], ...].
  template <class Member = std::vector<Vec3> T::*>
  Table& Points(std::string key, Member member, std::string doc) {
    Field f = MakeField(std::move(key), Kind::kPoints, std::move(doc));
    return Add(
        std::move(f), member,
        [](const YAML::Node& n) {
          std::vector<Vec3> points;
          for (const YAML::Node& p : n) points.push_back(DecodePoint(p));
          return points;
        },
        [](const std::vector<Vec3>& v) {
          YAML::Node n(YAML::NodeType::Sequence);
          for (const Vec3& p : v) n.push_back(EncodePoint(p));
          return n;
        },
        [](const std::vector<Vec3>& v) {
          for (const Vec3& p : v)
            if (!p.allFinite()) return false;
          return true;
        });
  }

  /// A TimeNs member written in `unit` (the key's suffix), in [min, max] of that unit.
  template <class Member = TimeNs T::*>
  Table& Duration(std::string key, Member member, TimeUnit unit, double min, double max,
                  std::string doc) {
    return Scaled(std::move(key), member, NsPer(unit), min, max, std::move(doc));
  }

  /// An integer member counted in a unit `per_key_unit` times smaller than the key's (a
  /// `rate_mbps` key of a member in bit/s: 1e6), bound to the nearest integer; [min, max]
  /// is in the key's unit.
  template <class Member>
  Table& Scaled(std::string key, Member member, double per_key_unit, double min, double max,
                std::string doc) {
    using I = MemberType<Member>;
    static_assert(std::is_integral_v<I>, "Scaled() needs an integer member");
    Field f = MakeField(std::move(key), Kind::kDouble, std::move(doc));
    f.min = min;
    f.max = max;
    const auto in_key_unit = [per_key_unit](I v) { return static_cast<double>(v) / per_key_unit; };
    return Add(
        std::move(f), member,
        [per_key_unit](const YAML::Node& n) {
          return static_cast<I>(std::llround(n.as<double>() * per_key_unit));
        },
        [in_key_unit](I v) { return YAML::Node(ShortestText(in_key_unit(v))); },
        [in_key_unit, min, max](I v) {
          const double x = in_key_unit(v);
          return x >= min && x <= max;
        });
  }

  /// A free-form YAML member (a map handed on as it is, e.g. a Python module's args).
  template <class Member = YAML::Node T::*>
  Table& Free(std::string key, Member member, std::string doc) {
    return Add(
        MakeField(std::move(key), Kind::kAny, std::move(doc)), member,
        [](const YAML::Node& n) { return YAML::Clone(n); },
        [](const YAML::Node& v) {
          return v.IsDefined() && !v.IsNull() ? YAML::Clone(v) : YAML::Node(YAML::NodeType::Map);
        },
        [](const YAML::Node&) { return true; });
  }

  /// A nested struct member, declared by its own table (a map in YAML).
  template <class U, class Member>
  Table& Section(std::string key, Member member, const Table<U>& table, std::string doc) {
    const auto access = Access(member);
    const auto nested = AddNested(key, Kind::kMap, YAML::NodeType::Map, table, std::move(doc));
    ops_.push_back(Op{[access, nested, key](T& value, const YAML::Node& n) {
                        access(value) = nested->Bind(n[key]);
                      },
                      [access, nested, key](const T& value, const std::string& path,
                                            std::vector<std::string>& errors) {
                        nested->CheckInto(access(const_cast<T&>(value)), Join(path, key), errors);
                      },
                      [access, nested, key](const T& value, YAML::Node& out) {
                        out[key] = nested->Emit(access(const_cast<T&>(value)));
                      }});
    return *this;
  }

  /// A list-of-structs member, each element declared by `table` (a list of maps).
  template <class U, class Member>
  Table& Sequence(std::string key, Member member, const Table<U>& table, std::string doc) {
    const auto access = Access(member);
    const auto nested =
        AddNested(key, Kind::kList, YAML::NodeType::Sequence, table, std::move(doc));
    ops_.push_back(Op{[access, nested, key](T& value, const YAML::Node& n) {
                        std::vector<U> items;
                        for (const YAML::Node& item : n[key]) items.push_back(nested->Bind(item));
                        access(value) = std::move(items);
                      },
                      [access, nested, key](const T& value, const std::string& path,
                                            std::vector<std::string>& errors) {
                        const std::vector<U>& items = access(const_cast<T&>(value));
                        for (std::size_t i = 0; i < items.size(); ++i)
                          nested->CheckInto(
                              items[i], Join(path, key) + "[" + std::to_string(i) + "]", errors);
                      },
                      [access, nested, key](const T& value, YAML::Node& out) {
                        YAML::Node list(YAML::NodeType::Sequence);
                        for (const U& item : access(const_cast<T&>(value)))
                          list.push_back(nested->Emit(item));
                        out[key] = list;
                      }});
    return *this;
  }

  /// Makes the last declared key required (it loses its default).
  Table& Required() {
    schema_->SetRequired(schema_->fields().back().key);
    return *this;
  }

  /// The schema derived from the declarations (shared, immutable once declared).
  std::shared_ptr<const Schema> schema() const { return schema_; }

  /// The struct of a node that schema() resolved (every key present).
  T Bind(const YAML::Node& resolved) const {
    T value{};
    for (const Op& op : ops_) op.bind(value, resolved);
    return value;
  }

  /// Resolves `node` (defaults filled in) and binds it. Throws ValidationError with
  /// `file:line: key: problem` lines.
  T Parse(const YAML::Node& node, const Where& where) const {
    std::vector<std::string> errors;
    const YAML::Node resolved = schema_->Resolve(node, where, errors);
    if (!errors.empty()) throw ValidationError(std::move(errors));
    return Bind(resolved);
  }

  /// Range problems of a value built in C++ ("key: 7 is out of range [0, 5]"), keys
  /// prefixed by `path`; empty when every declared member is within its range.
  std::vector<std::string> Check(const T& value, const std::string& path = "") const {
    std::vector<std::string> errors;
    CheckInto(value, path, errors);
    return errors;
  }

  /// `value` as a resolved YAML map (every declared key), the inverse of Bind.
  YAML::Node Emit(const T& value) const {
    YAML::Node out(YAML::NodeType::Map);
    for (const Op& op : ops_) op.emit(value, out);
    return out;
  }

  /// Appends Check(value, path) to `errors`.
  void CheckInto(const T& value, const std::string& path, std::vector<std::string>& errors) const {
    for (const Op& op : ops_) op.check(value, path, errors);
  }

 private:
  struct Op {
    std::function<void(T&, const YAML::Node&)> bind;
    std::function<void(const T&, const std::string&, std::vector<std::string>&)> check;
    std::function<void(const T&, YAML::Node&)> emit;
  };

  static std::string Join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

  // The type a member pointer or accessor refers to.
  template <class Member>
  using MemberType = std::remove_cvref_t<std::invoke_result_t<Member, T&>>;

  // A member pointer or an accessor (a callable T& -> M&) as an accessor.
  template <class Member>
  static auto Access(Member member) {
    return [member](T& value) -> MemberType<Member>& { return std::invoke(member, value); };
  }

  // [x, y, z] as a Vec3.
  static Vec3 DecodePoint(const YAML::Node& n) {
    return Vec3(n[0].as<double>(), n[1].as<double>(), n[2].as<double>());
  }

  // A Vec3 as a flow sequence [x, y, z].
  static YAML::Node EncodePoint(const Vec3& v) {
    YAML::Node n(YAML::NodeType::Sequence);
    n.SetStyle(YAML::EmitterStyle::Flow);
    for (int i = 0; i < 3; ++i) n.push_back(ShortestText(v[i]));
    return n;
  }

  // Declares a field of `kind` whose elements follow `table`, empty (`empty`) by
  // default; returns the shared copy of `table` its operations use.
  template <class U>
  std::shared_ptr<const Table<U>> AddNested(const std::string& key, Kind kind,
                                            YAML::NodeType::value empty, const Table<U>& table,
                                            std::string doc) {
    Field f = MakeField(key, kind, std::move(doc));
    f.element = table.schema();
    f.default_value = YAML::Node(empty);
    schema_->Add(std::move(f));
    return std::make_shared<const Table<U>>(table);
  }

  // A scalar-like member: its default is the member's value in T{}.
  template <class Member, class Decode, class Encode, class Valid>
  Table& Add(Field field, Member member, Decode decode, Encode encode, Valid valid) {
    const auto access = Access(member);
    T defaults{};
    field.default_value = encode(access(defaults));
    const std::string key = field.key;
    const Field* declared = &schema_->Add(std::move(field)).fields().back();
    const std::string problem = declared->min && declared->max
                                    ? " is out of range [" + ShortestText(*declared->min) + ", " +
                                          ShortestText(*declared->max) + "]"
                                    : std::string(" is not finite");
    ops_.push_back(
        Op{[access, decode, key](T& value, const YAML::Node& n) { access(value) = decode(n[key]); },
           [access, encode, valid, key, problem](const T& value, const std::string& path,
                                                 std::vector<std::string>& errors) {
             const auto& member_value = access(const_cast<T&>(value));
             if (!valid(member_value)) {
               YAML::Emitter text;
               text << YAML::Flow << encode(member_value);
               errors.push_back(Join(path, key) + ": " + text.c_str() + problem);
             }
           },
           [access, encode, key](const T& value, YAML::Node& out) {
             out[key] = encode(access(const_cast<T&>(value)));
           }});
    return *this;
  }

  // A std::string member (free text or a path: the field's kind says which), bound as
  // it is written.
  template <class Member>
  Table& AddString(Field field, Member member) {
    return Add(
        std::move(field), member, [](const YAML::Node& n) { return n.as<std::string>(); },
        [](const std::string& v) { return YAML::Node(v); },
        [](const std::string&) { return true; });
  }

  std::shared_ptr<Schema> schema_;
  std::vector<Op> ops_;
};

}  // namespace swarmsim::params
