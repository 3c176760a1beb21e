#include "io/flight_test.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <deque>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/airspeed.hpp"
#include "core/atmosphere.hpp"
#include "core/constants.hpp"
#include "core/case.hpp"
#include "io/units.hpp"

namespace phugoid::io {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

const std::vector<std::string_view> flight_test_keys{"file",    "layout",  "columns",        "units",
                                                     "speed_is", "isa_offset", "window",     "channels",
                                                     "joint",   "drift",   "missing_values", "delimiter",
                                                     "decimal_comma", "header"};

void check_keys(const Node& node, const std::string& path, const std::vector<std::string_view>& keys) {
    if (node.kind != Node::Kind::map)
        fail(node.where, path, fmt::format("expected a mapping (keys: {}), got {}", fmt::join(keys, ", "), found(node)));
    for (const Entry& e : node.entries)
        if (std::find(keys.begin(), keys.end(), e.key) == keys.end())
            fail(e.key_where, join(path, e.key),
                 fmt::format("unknown key{} (valid keys: {})", did_you_mean(e.key, keys), fmt::join(keys, ", ")));
}

const Node* find(const Node& map, std::string_view key) {
    for (const Entry& e : map.entries)
        if (e.key == key) return &e.value;
    return nullptr;
}

std::string scalar(const Node& node, const std::string& path, std::string_view expected) {
    if (node.kind != Node::Kind::scalar || node.text.empty())
        fail(node.where, path, fmt::format("expected {}, got {}", expected, found(node)));
    return node.text;
}

bool read_bool(const Node& node, const std::string& path) {
    const std::string t = scalar(node, path, "true or false");
    if (t == "true" || t == "yes") return true;
    if (t == "false" || t == "no") return false;
    fail(node.where, path, fmt::format("expected true or false, got {}", in_quotes(t)));
}

double quantity(const Node& node, const std::string& path, Dimension d) {
    const std::string t = scalar(node, path, describe(d));
    const QuantityResult q = parse_quantity(t, d);
    if (!q.quantity) fail(node.where, path, q.error);
    return q.quantity->value_si;
}

std::optional<Quantity> quantity_of(std::string_view name) {
    for (std::size_t i = 0; i < quantity_count; ++i)
        if (quantity_names[i] == name) return static_cast<Quantity>(i);
    return std::nullopt;
}

Dimension dimension_of(Quantity q) {
    switch (q) {
        case Quantity::time: return Dimension::time;
        case Quantity::speed: return Dimension::speed;
        case Quantity::altitude: return Dimension::length;
        case Quantity::temperature: return Dimension::temperature;
        default: return Dimension::angle;
    }
}

// The factor to the quantity's reported unit (s, m/s, m, deg, K) of a unit as written.
std::optional<double> unit_factor(Quantity q, std::string_view unit) {
    // Milliseconds, for a recording's clock: not a unit of the case files' quantities.
    if (q == Quantity::time && unit == "ms") return 1e-3;
    // degC, an affine unit (its offset in unit_offset): allowed for a temperature column alone, where
    // the case files' temperatures are differences (isa_offset).
    if (q == Quantity::temperature && unit == "degC") return 1.0;
    const QuantityResult r = parse_quantity(fmt::format("1 {}", unit), dimension_of(q));
    if (!r.quantity) return std::nullopt;
    const double si = r.quantity->value_si;
    return dimension_of(q) == Dimension::angle ? si * constants::rad_deg : si;
}

double unit_offset(Quantity q, std::string_view unit) {
    return q == Quantity::temperature && unit == "degC" ? 273.15 : 0.0;
}

// A unit's example, for the message of a column mapped without one.
std::string_view unit_example(Quantity q) {
    switch (q) {
        case Quantity::speed: return "kt";
        case Quantity::altitude: return "ft";
        case Quantity::temperature: return "degC";
        default: return "deg";
    }
}

// The units a column of the quantity takes, for the message of a unit not understood.
std::string_view units_accepted(Quantity q) {
    switch (q) {
        case Quantity::time: return "s, ms, min, h";
        case Quantity::speed: return "m/s, km/h, kt, mph, ft/s";
        case Quantity::altitude: return "m, km, ft";
        case Quantity::temperature: return "K, degC";
        default: return "deg, rad";
    }
}

std::vector<Quantity> read_channel_list(const Node& node, const std::string& path, const FlightTestSpec& spec) {
    if (node.kind != Node::Kind::sequence || node.items.empty())
        fail(node.where, path, fmt::format("expected a list of speed, altitude, pitch, got {}", found(node)));
    std::vector<Quantity> out;
    std::vector<std::string_view> mapped;
    for (Quantity q : {Quantity::speed, Quantity::altitude, Quantity::pitch})
        if (spec.mapped(q)) mapped.push_back(quantity_name(q));
    for (std::size_t i = 0; i < node.items.size(); ++i) {
        const std::string t = scalar(node.items[i], item_path(path, i), "speed, altitude or pitch");
        const auto q = quantity_of(t);
        if (!q || !(q == Quantity::speed || q == Quantity::altitude || q == Quantity::pitch))
            fail(node.items[i].where, item_path(path, i),
                 fmt::format("expected speed, altitude or pitch, got {}", in_quotes(t)));
        if (!spec.mapped(*q))
            fail(node.items[i].where, item_path(path, i),
                 fmt::format("{} is not mapped in flight_test.columns (mapped: {})", t, fmt::join(mapped, ", ")));
        if (std::find(out.begin(), out.end(), *q) != out.end())
            fail(node.items[i].where, item_path(path, i), fmt::format("{} is listed twice", t));
        out.push_back(*q);
    }
    return out;
}

}  // namespace

std::string_view quantity_name(Quantity q) { return quantity_names[static_cast<std::size_t>(q)]; }
std::string_view si_unit_of(Quantity q) {
    switch (q) {
        case Quantity::time: return "s";
        case Quantity::speed: return "m/s";
        case Quantity::altitude: return "m";
        case Quantity::temperature: return "K";
        default: return "deg";
    }
}

FlightTestSpec read_flight_test(const Node& node, const std::string& path) {
    check_keys(node, path, flight_test_keys);
    FlightTestSpec spec;
    const Node* file = find(node, "file");
    if (!file) fail(node.where, path, "missing required key \"file\" (the recording, a CSV file)");
    spec.file_where = file->where;
    {
        const std::string f = scalar(*file, join(path, "file"), "a file name such as \"run1.csv\"");
        std::filesystem::path p(f);
        const std::string& source = file->where.file;
        if (p.is_relative() && !source.empty() && source != "<stdin>" && source != "--set")
            p = std::filesystem::path(source).parent_path() / p;
        spec.file = p.lexically_normal().string();
    }
    {
        std::error_code ec;
        spec.columns_layout = std::filesystem::is_directory(spec.file, ec);
    }
    if (const Node* layout = find(node, "layout")) {
        const std::string t = scalar(*layout, join(path, "layout"), "table or columns");
        if (t == "columns") spec.columns_layout = true;
        else if (t == "table") spec.columns_layout = false;
        else fail(layout->where, join(path, "layout"), fmt::format("expected table or columns, got {}", in_quotes(t)));
    }
    const Node* speed_is = find(node, "speed_is");
    if (speed_is) {
        const std::string t = scalar(*speed_is, join(path, "speed_is"), "tas or cas");
        if (t == "cas") spec.speed_is_cas = true;
        else if (t != "tas") fail(speed_is->where, join(path, "speed_is"), fmt::format("expected tas or cas, got {}", in_quotes(t)));
    }
    if (const Node* d = find(node, "delimiter")) {
        const std::string t = scalar(*d, join(path, "delimiter"), "auto, \",\", \";\", tab or space");
        if (t == "auto") spec.delimiter = 0;
        else if (t == "," || t == ";") spec.delimiter = t[0];
        else if (t == "tab") spec.delimiter = '\t';
        else if (t == "space") spec.delimiter = ' ';
        else fail(d->where, join(path, "delimiter"), fmt::format("expected auto, \",\", \";\", tab or space, got {}", in_quotes(t)));
    }
    if (const Node* d = find(node, "decimal_comma")) spec.decimal_comma = read_bool(*d, join(path, "decimal_comma"));
    if (const Node* d = find(node, "delimiter"); d != nullptr && spec.decimal_comma && spec.delimiter == ',')
        fail(d->where, join(path, "delimiter"),
             "with decimal_comma the delimiter must be \";\", tab or space");
    if (const Node* h = find(node, "header")) spec.header = read_bool(*h, join(path, "header"));

    const Node* columns = find(node, "columns");
    if (!columns) fail(node.where, path, "missing required key \"columns\" (quantity: column header or index)");
    const std::string cpath = join(path, "columns");
    const std::vector<std::string_view> quantity_keys(quantity_names.begin(), quantity_names.end());
    check_keys(*columns, cpath, quantity_keys);
    const Node* units = find(node, "units");
    if (units) check_keys(*units, join(path, "units"), quantity_keys);
    for (const Entry& e : columns->entries) {
        const Quantity q = *quantity_of(e.key);
        ColumnRef ref;
        ref.where = e.value.where;
        const std::string t = scalar(e.value, join(cpath, e.key), "a column header or a 1-based column index");
        std::size_t index = 0;
        const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), index);
        if (ec == std::errc() && ptr == t.data() + t.size() && e.value.text == t && index >= 1) ref.index = index;
        else ref.header = t;
        const Node* unit = units ? find(*units, e.key) : nullptr;
        if (!unit && q != Quantity::time)
            fail(e.key_where, join(join(path, "units"), e.key),
                 fmt::format("{} is mapped to column {} but has no unit: give flight_test.units.{} (e.g. {}); a "
                             "silent SI default would be a silent wrong number",
                             e.key, in_quotes(t), e.key, unit_example(q)));
        ref.unit = unit ? scalar(*unit, join(join(path, "units"), e.key), "a unit") : std::string("s");
        const auto f = unit_factor(q, ref.unit);
        if (!f)
            fail(unit != nullptr ? unit->where : e.value.where, join(join(path, "units"), e.key),
                 fmt::format("expected a unit of {} ({}), got {}", dimension_name(dimension_of(q)), units_accepted(q),
                             in_quotes(ref.unit)));
        ref.to_si = *f;
        ref.offset = unit_offset(q, ref.unit);
        spec.columns[static_cast<std::size_t>(q)] = ref;
    }
    if (units)
        for (const Entry& e : units->entries)
            if (!spec.mapped(*quantity_of(e.key)))
                fail(e.key_where, join(join(path, "units"), e.key),
                     fmt::format("{} has a unit but no column in flight_test.columns", e.key));
    if (!spec.mapped(Quantity::time)) fail(columns->where, cpath, "missing required key \"time\" (the time column)");
    if (!spec.mapped(Quantity::speed) && !spec.mapped(Quantity::altitude) && !spec.mapped(Quantity::pitch))
        fail(columns->where, cpath, "map at least one of speed, altitude, pitch");

    const Node* window = find(node, "window");
    if (!window) fail(node.where, path, "missing required key \"window\" ([start, end] times, or auto)");
    spec.window_where = window->where;
    const std::string wpath = join(path, "window");
    if (window->kind == Node::Kind::scalar && window->text == "auto") {
        spec.auto_window = AutoWindow{};
    } else if (window->kind == Node::Kind::map) {
        check_keys(*window, wpath, {"auto"});
        const Node* a = find(*window, "auto");
        if (a == nullptr) fail(window->where, wpath, "expected {auto: {...}}, [start, end] or auto");
        AutoWindow aw;
        if (a->kind == Node::Kind::map) {
            check_keys(*a, join(wpath, "auto"), {"search", "elevator_tolerance", "settle"});
            if (const Node* s = find(*a, "search")) {
                if (s->kind != Node::Kind::sequence || s->items.size() != 2)
                    fail(s->where, join(join(wpath, "auto"), "search"), fmt::format("expected [start, end] times, got {}", found(*s)));
                aw.search_s = std::array<double, 2>{quantity(s->items[0], join(join(wpath, "auto"), "search"), Dimension::time),
                                                    quantity(s->items[1], join(join(wpath, "auto"), "search"), Dimension::time)};
            }
            if (const Node* t = find(*a, "elevator_tolerance"))
                aw.tolerance_deg = quantity(*t, join(join(wpath, "auto"), "elevator_tolerance"), Dimension::angle) * constants::rad_deg;
            if (const Node* t = find(*a, "settle")) aw.settle_s = quantity(*t, join(join(wpath, "auto"), "settle"), Dimension::time);
        } else if (a->kind != Node::Kind::null) {
            fail(a->where, join(wpath, "auto"), fmt::format("expected a mapping (search, elevator_tolerance, settle), got {}", found(*a)));
        }
        spec.auto_window = aw;
    } else if (window->kind == Node::Kind::sequence && window->items.size() == 2) {
        const double a = quantity(window->items[0], item_path(wpath, 0), Dimension::time);
        const double b = quantity(window->items[1], item_path(wpath, 1), Dimension::time);
        if (!(a < b)) fail(window->where, wpath, fmt::format("expected start < end, got [{:g} s, {:g} s]", a, b));
        spec.window_s = std::array<double, 2>{a, b};
    } else {
        fail(window->where, wpath, fmt::format("expected [start, end] (times such as \"100 s\") or auto, got {}", found(*window)));
    }
    if (spec.speed_is_cas && !spec.mapped(Quantity::altitude))
        fail(speed_is->where, join(path, "speed_is"),
             "speed_is: cas needs the altitude column (flight_test.columns.altitude): the pressure altitude gives the "
             "static pressure");
    if (spec.auto_window && !spec.mapped(Quantity::elevator))
        fail(window->where, wpath,
             "window: auto needs the elevator column (flight_test.columns.elevator): the window is where the "
             "elevator is held");

    if (const Node* c = find(node, "channels")) spec.channels = read_channel_list(*c, join(path, "channels"), spec);
    else
        for (Quantity q : {Quantity::speed, Quantity::altitude, Quantity::pitch})
            if (spec.mapped(q)) spec.channels.push_back(q);
    if (const Node* j = find(node, "joint")) spec.joint = read_channel_list(*j, join(path, "joint"), spec);
    else spec.joint = spec.channels;
    if (const Node* d = find(node, "drift")) {
        const std::string t = scalar(*d, join(path, "drift"), "constant, linear or quadratic");
        if (t == "constant") spec.drift = identify::Drift::constant;
        else if (t == "linear") spec.drift = identify::Drift::linear;
        else if (t == "quadratic") spec.drift = identify::Drift::quadratic;
        else fail(d->where, join(path, "drift"), fmt::format("expected constant, linear or quadratic, got {}", in_quotes(t)));
    }
    if (const Node* o = find(node, "isa_offset")) spec.isa_offset_K = quantity(*o, join(path, "isa_offset"), Dimension::temperature);
    if (const Node* m = find(node, "missing_values")) {
        if (m->kind != Node::Kind::sequence) fail(m->where, join(path, "missing_values"), fmt::format("expected a list of numbers, got {}", found(*m)));
        for (std::size_t i = 0; i < m->items.size(); ++i)
            spec.missing_values.push_back(quantity(m->items[i], item_path(join(path, "missing_values"), i), Dimension::dimensionless));
    }
    return spec;
}

SimulateSpec read_simulate(const Node& node, const std::string& path) {
    check_keys(node, path, {"model", "start", "amplitude", "perturbation", "duration", "sample_interval", "start_time", "seed",
                            "noise", "drift", "units", "elevator"});
    SimulateSpec out;
    SyntheticSettings& s = out.settings;
    if (const Node* m = find(node, "model")) {
        const std::string t = scalar(*m, join(path, "model"), "nonlinear or linear");
        if (t == "linear") s.model = SyntheticModel::linear;
        else if (t != "nonlinear") fail(m->where, join(path, "model"), fmt::format("expected nonlinear or linear, got {}", in_quotes(t)));
    }
    if (const Node* m = find(node, "start")) {
        const std::string t = scalar(*m, join(path, "start"), "phugoid or perturbation");
        if (t == "perturbation") out.perturbation = 1;
        else if (t != "phugoid")
            fail(m->where, join(path, "start"), fmt::format("expected phugoid or perturbation, got {}", in_quotes(t)));
    }
    if (const Node* n = find(node, "perturbation")) {
        const std::string t = scalar(*n, join(path, "perturbation"), "a whole number >= 1");
        std::size_t v = 0;
        const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
        if (ec != std::errc() || ptr != t.data() + t.size() || v < 1)
            fail(n->where, join(path, "perturbation"), fmt::format("expected a whole number >= 1, got {}", in_quotes(t)));
        if (out.perturbation) out.perturbation = v;
        out.perturbation_where = n->where;
    }
    if (const Node* a = find(node, "amplitude")) s.amplitude_mps = quantity(*a, join(path, "amplitude"), Dimension::speed);
    const Node* duration = find(node, "duration");
    if (!duration) fail(node.where, path, "missing required key \"duration\" (the record's length, e.g. \"200 s\")");
    s.duration_s = quantity(*duration, join(path, "duration"), Dimension::time);
    out.duration_given = true;
    if (!(s.duration_s > 0.0 && s.duration_s <= 86400.0))
        fail(duration->where, join(path, "duration"), "expected a duration > 0 and at most 24 h");
    if (const Node* d = find(node, "sample_interval")) {
        s.sample_interval_s = quantity(*d, join(path, "sample_interval"), Dimension::time);
        if (!(s.sample_interval_s > 0.0)) fail(d->where, join(path, "sample_interval"), "expected a time > 0");
    }
    if (s.duration_s / s.sample_interval_s > 1e6)
        fail(duration->where, join(path, "duration"), "more than 1 000 000 samples: lengthen sample_interval");
    if (const Node* d = find(node, "start_time")) s.start_time_s = quantity(*d, join(path, "start_time"), Dimension::time);
    if (const Node* d = find(node, "seed")) {
        const std::string t = scalar(*d, join(path, "seed"), "a whole number >= 0");
        std::uint64_t v = 0;
        const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
        if (ec != std::errc() || ptr != t.data() + t.size())
            fail(d->where, join(path, "seed"), fmt::format("expected a whole number >= 0, got {}", in_quotes(t)));
        s.seed = v;
    }
    auto levels = [&](const Node& n, const std::string& p, SensorLevels& l, bool coloured) {
        std::vector<std::string_view> keys{"speed", "altitude", "pitch", "alpha"};
        if (coloured) keys.push_back("time_constant");
        check_keys(n, p, keys);
        if (const Node* v = find(n, "speed")) l.speed_mps = quantity(*v, join(p, "speed"), Dimension::speed);
        if (const Node* v = find(n, "altitude")) l.altitude_m = quantity(*v, join(p, "altitude"), Dimension::length);
        if (const Node* v = find(n, "pitch")) l.pitch_deg = quantity(*v, join(p, "pitch"), Dimension::angle) * constants::rad_deg;
        if (const Node* v = find(n, "alpha")) l.alpha_deg = quantity(*v, join(p, "alpha"), Dimension::angle) * constants::rad_deg;
        if (coloured)
            if (const Node* v = find(n, "time_constant")) {
                s.time_constant_s = quantity(*v, join(p, "time_constant"), Dimension::time);
                if (!(s.time_constant_s > 0.0)) fail(v->where, join(p, "time_constant"), "expected a time > 0");
            }
        for (double x : {l.speed_mps, l.altitude_m, l.pitch_deg, l.alpha_deg})
            if (x < 0.0) fail(n.where, p, "noise levels are standard deviations: each must be >= 0");
    };
    if (const Node* n = find(node, "noise")) {
        const std::string np = join(path, "noise");
        check_keys(*n, np, {"white", "coloured", "gust"});
        if (const Node* w = find(*n, "white")) levels(*w, join(np, "white"), s.white, false);
        if (const Node* c = find(*n, "coloured")) levels(*c, join(np, "coloured"), s.coloured, true);
        if (const Node* g = find(*n, "gust")) {
            s.gust_mps = quantity(*g, join(np, "gust"), Dimension::speed);
            if (s.gust_mps < 0.0) fail(g->where, join(np, "gust"), "expected a speed >= 0");
        }
    }
    if (const Node* d = find(node, "drift")) {
        const std::string dp = join(path, "drift");
        check_keys(*d, dp, {"speed", "altitude", "pitch"});
        if (const Node* v = find(*d, "speed")) s.drift_speed_mps2 = quantity(*v, join(dp, "speed"), Dimension::acceleration);
        if (const Node* v = find(*d, "altitude")) s.drift_altitude_mps = quantity(*v, join(dp, "altitude"), Dimension::speed);
        if (const Node* v = find(*d, "pitch")) {
            // deg/s: an angle per second, written "0.01 deg/s" (or a bare number in rad/s).
            std::string t = scalar(*v, join(dp, "pitch"), "an angular rate such as \"0.001 deg/s\"");
            double factor = 1.0;
            if (t.size() > 2 && t.substr(t.size() - 2) == "/s") t = t.substr(0, t.size() - 2);
            else factor = constants::rad_deg;  // a bare number: rad/s
            const QuantityResult q = parse_quantity(t, Dimension::angle);
            if (!q.quantity) fail(v->where, join(dp, "pitch"), "expected an angular rate such as \"0.001 deg/s\"");
            s.drift_pitch_deg_s = q.quantity->unit.empty() ? q.quantity->value_si * factor
                                                             : q.quantity->value_si * constants::rad_deg;
        }
    }
    if (const Node* u = find(node, "units")) {
        const std::string up = join(path, "units");
        check_keys(*u, up, {"speed", "altitude", "pitch", "alpha", "elevator"});
        const std::array<Quantity, 5> qs{Quantity::speed, Quantity::altitude, Quantity::pitch, Quantity::alpha, Quantity::elevator};
        for (std::size_t i = 0; i < qs.size(); ++i)
            if (const Node* v = find(*u, quantity_name(qs[i]))) {
                const std::string t = scalar(*v, join(up, quantity_name(qs[i])), "a unit");
                if (!unit_factor(qs[i], t)) fail(v->where, join(up, quantity_name(qs[i])), fmt::format("expected a unit of {}, got {}", dimension_name(dimension_of(qs[i])), in_quotes(t)));
                out.units[i] = t;
            }
    }
    if (const Node* e = find(node, "elevator")) s.elevator_deg = quantity(*e, join(path, "elevator"), Dimension::angle) * constants::rad_deg;
    return out;
}

namespace {

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
    return s;
}

struct Field {
    std::string_view text;
    int column = 1;  // 1-based character column of the field's start
};

std::vector<Field> split(std::string_view line, char delimiter) {
    std::vector<Field> out;
    if (delimiter == ' ') {
        std::size_t i = 0;
        while (i < line.size()) {
            while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
            if (i >= line.size()) break;
            const std::size_t start = i;
            while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
            out.push_back({line.substr(start, i - start), static_cast<int>(start) + 1});
        }
        return out;
    }
    std::size_t start = 0;
    for (;;) {
        const std::size_t end = line.find(delimiter, start);
        out.push_back({line.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start),
                       static_cast<int>(start) + 1});
        if (end == std::string_view::npos) break;
        start = end + 1;
    }
    return out;
}

bool is_missing_word(std::string_view t) {
    std::string lower(t);
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return lower.empty() || lower == "nan" || lower == "inf" || lower == "-inf" || lower == "+inf" || lower == "-nan";
}

std::optional<double> parse_number(std::string_view t, bool decimal_comma) {
    std::string s(t);
    if (decimal_comma) std::replace(s.begin(), s.end(), ',', '.');
    const char* b = s.data();
    if (!s.empty() && s[0] == '+') ++b;
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(b, s.data() + s.size(), v);
    if (ec != std::errc() || ptr != s.data() + s.size()) return std::nullopt;
    return v;
}

// One recorded value in the quantity's reported unit; NaN where missing. Throws at a field that is
// neither a number nor a missing marker.
double read_value(const FlightTestSpec& spec, std::size_t qi, std::string_view raw, const Location& at,
                  const std::string& column) {
    const std::string_view t = trim(raw);
    if (is_missing_word(t)) return nan;
    const auto parsed = parse_number(t, spec.decimal_comma);
    if (!parsed) {
        const bool comma = !spec.decimal_comma && parse_number(t, true).has_value();
        throw InputError(at, "",
                         fmt::format("{} (column {}): expected a number, got {}{}", quantity_names[qi], in_quotes(column),
                                     in_quotes(t), comma ? " (set flight_test.decimal_comma: true for a decimal comma)" : ""));
    }
    const double v = *parsed * spec.columns[qi]->to_si + spec.columns[qi]->offset;
    const bool sentinel =
        std::find(spec.missing_values.begin(), spec.missing_values.end(), *parsed) != spec.missing_values.end();
    // A placeholder: acquisition systems fill channels without data with denormal-range values.
    const bool placeholder = *parsed != 0.0 && std::abs(*parsed) < 1e-30;
    return sentinel || placeholder || !std::isfinite(v) ? nan : v;
}

// Every row's time present and strictly increasing over the whole record.
void check_time(Recording& rec, double v, const Location& at, std::string_view raw) {
    const auto qi = static_cast<std::size_t>(Quantity::time);
    if (!std::isfinite(v))
        throw InputError(at, "",
                         fmt::format("time (column {}) is missing ({}): every row needs its time",
                                     in_quotes(rec.column_names[qi]), trim(raw).empty() ? "empty" : printable(trim(raw))));
    if (!rec.time_s.empty() && !(v > rec.time_s.back())) {
        const std::size_t r = rec.time_s.size() - 1;
        throw InputError(at, "",
                         fmt::format("time {:g} s is not after {:g} s (line {}): time must increase strictly", v,
                                     rec.time_s.back(), rec.where(qi, r).line));
    }
    rec.time_s.push_back(v);
}

}  // namespace

Location Recording::where(std::size_t q, std::size_t r) const {
    if (columns_layout) return {files[q], lines[q][r], 1};
    return {file, line[r], static_cast<int>(column_index[q])};
}

Recording parse_recording(const FlightTestSpec& spec, const std::string& file, std::string_view text) {
    Recording rec;
    rec.file = file;
    std::vector<std::pair<int, std::string_view>> lines;
    {
        int n = 0;
        std::size_t start = 0;
        while (start <= text.size()) {
            const std::size_t end = text.find('\n', start);
            std::string_view l = text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start);
            ++n;
            if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
            const std::string_view tl = trim(l);
            if (!tl.empty() && tl.front() != '#') lines.emplace_back(n, l);
            if (end == std::string_view::npos) break;
            start = end + 1;
        }
    }
    if (lines.empty()) throw InputError({file, 1, 1}, "", "the recording has no data lines");
    char delimiter = spec.delimiter;
    if (delimiter == 0) {
        const std::string_view first = lines.front().second;
        std::size_t best = 0;
        delimiter = ' ';
        for (char c : {',', ';', '\t'}) {
            const auto count = static_cast<std::size_t>(std::count(first.begin(), first.end(), c));
            if (count > best) {
                best = count;
                delimiter = c;
            }
        }
    }
    std::vector<std::string> headers;
    std::size_t fields = 0;
    std::size_t data_start = 0;
    if (spec.header) {
        for (const Field& f : split(lines.front().second, delimiter)) {
            std::string_view h = trim(f.text);
            if (h.size() >= 2 && h.front() == '"' && h.back() == '"') h = h.substr(1, h.size() - 2);
            headers.emplace_back(trim(h));
        }
        fields = headers.size();
        data_start = 1;
    } else {
        fields = split(lines.front().second, delimiter).size();
    }
    const Location header_where{file, lines.front().first, 1};
    for (std::size_t qi = 0; qi < quantity_count; ++qi) {
        const auto& ref = spec.columns[qi];
        if (!ref) continue;
        std::size_t index = 0;
        if (ref->header) {
            const auto it = std::find(headers.begin(), headers.end(), *ref->header);
            if (it == headers.end()) {
                std::vector<std::string_view> names(headers.begin(), headers.end());
                fail(ref->where, fmt::format("flight_test.columns.{}", quantity_names[qi]),
                     fmt::format("{} has no column {}{} (columns: {})", file, in_quotes(*ref->header),
                                 did_you_mean(*ref->header, names), fmt::join(names, ", ")));
            }
            index = static_cast<std::size_t>(it - headers.begin()) + 1;
        } else {
            index = *ref->index;
            if (index > fields)
                fail(ref->where, fmt::format("flight_test.columns.{}", quantity_names[qi]),
                     fmt::format("column {} does not exist: {} has {} columns", index, file, fields));
        }
        rec.column_index[qi] = index;
        rec.column_names[qi] = headers.empty() ? fmt::format("column {}", index) : headers[index - 1];
        rec.values[qi].reserve(lines.size());
    }
    (void)header_where;
    for (std::size_t li = data_start; li < lines.size(); ++li) {
        const auto& [number, line] = lines[li];
        const std::vector<Field> f = split(line, delimiter);
        if (f.size() != fields)
            throw InputError({file, number, 1}, "",
                             fmt::format("{} fields, where the {} has {}", f.size(), spec.header ? "header" : "first line", fields));
        rec.line.push_back(number);
        for (std::size_t qi = 0; qi < quantity_count; ++qi) {
            if (rec.column_index[qi] == 0) continue;
            const Field& field = f[rec.column_index[qi] - 1];
            const Location at{file, number, static_cast<int>(rec.column_index[qi])};
            const double v = read_value(spec, qi, field.text, at, rec.column_names[qi]);
            if (static_cast<Quantity>(qi) == Quantity::time) check_time(rec, v, at, field.text);
            rec.values[qi].push_back(v);
        }
    }
    rec.rows = rec.time_s.size();
    if (rec.rows == 0) throw InputError({file, lines.front().first, 1}, "", "the recording has a header but no data rows");
    return rec;
}

namespace {
std::string read_text(const std::string& path, const std::string& what) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw IoError(fmt::format("cannot read {} ({})", path, what));
    std::ostringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
}
}  // namespace

Recording parse_columns(const FlightTestSpec& spec, const std::string& folder,
                        const std::array<std::optional<std::pair<std::string, std::string>>, quantity_count>& files) {
    Recording rec;
    rec.file = folder;
    rec.columns_layout = true;
    std::vector<std::string> counts;
    std::optional<std::size_t> rows;
    bool unequal = false;
    for (std::size_t qi = 0; qi < quantity_count; ++qi) {
        if (!files[qi]) continue;
        const auto& [name, text] = *files[qi];
        rec.files[qi] = name;
        rec.column_index[qi] = 1;
        rec.column_names[qi] = std::filesystem::path(name).filename().string();
        std::vector<std::pair<int, std::string_view>> values;
        int n = 0;
        std::size_t start = 0;
        bool first = true;
        while (start <= text.size()) {
            const std::size_t end = text.find('\n', start);
            std::string_view l = std::string_view(text).substr(start, end == std::string::npos ? std::string_view::npos : end - start);
            ++n;
            const std::string_view tl = trim(l);
            if (!tl.empty() && tl.front() != '#') {
                // A first line that is not a number (nor a missing marker) is a header.
                const bool header = first && !is_missing_word(tl) && !parse_number(tl, spec.decimal_comma);
                if (!header) values.emplace_back(n, tl);
                first = false;
            }
            if (end == std::string::npos) break;
            start = end + 1;
        }
        counts.push_back(fmt::format("{} {} values", name, values.size()));
        if (rows && *rows != values.size()) unequal = true;
        if (!rows) rows = values.size();
        for (const auto& [line, t] : values) {
            rec.lines[qi].push_back(line);
            const Location at{name, line, 1};
            const double v = read_value(spec, qi, t, at, rec.column_names[qi]);
            if (static_cast<Quantity>(qi) == Quantity::time) check_time(rec, v, at, t);
            rec.values[qi].push_back(v);
        }
    }
    if (unequal)
        throw InputError({folder, 0, 0}, "flight_test.file",
                         fmt::format("the column files have different numbers of values: {}", fmt::join(counts, ", ")));
    rec.rows = rec.time_s.size();
    if (rec.rows == 0) throw InputError({folder, 0, 0}, "flight_test.file", "the column files hold no values");
    return rec;
}

Recording read_recording(const FlightTestSpec& spec) {
    if (spec.columns_layout) {
        std::array<std::optional<std::pair<std::string, std::string>>, quantity_count> files;
        for (std::size_t qi = 0; qi < quantity_count; ++qi) {
            const auto& ref = spec.columns[qi];
            if (!ref) continue;
            if (!ref->header)
                fail(ref->where, fmt::format("flight_test.columns.{}", quantity_names[qi]),
                     "layout: columns names each quantity's file, not a column index");
            std::optional<std::string> found_path;
            for (const char* ext : {"", ".csv", ".txt"}) {
                const std::filesystem::path p = std::filesystem::path(spec.file) / (*ref->header + ext);
                std::error_code ec;
                if (std::filesystem::is_regular_file(p, ec)) {
                    found_path = p.string();
                    break;
                }
            }
            if (!found_path)
                fail(ref->where, fmt::format("flight_test.columns.{}", quantity_names[qi]),
                     fmt::format("the folder {} has no file {} (nor with .csv or .txt)", spec.file, in_quotes(*ref->header)));
            files[qi] = std::pair{*found_path, read_text(*found_path, "flight_test.file")};
        }
        return parse_columns(spec, spec.file, files);
    }
    std::ifstream in(spec.file, std::ios::binary);
    if (!in) throw IoError(fmt::format("cannot read {} (flight_test.file)", spec.file));
    std::ostringstream buffer;
    buffer << in.rdbuf();
    return parse_recording(spec, spec.file, buffer.str());
}

void convert_calibrated_airspeed(const FlightTestSpec& spec, Recording& rec, const Window& w, double isa_offset_K) {
    if (!spec.speed_is_cas) return;
    std::vector<double>& V = rec.values[static_cast<std::size_t>(Quantity::speed)];
    const std::vector<double>& H = rec.values[static_cast<std::size_t>(Quantity::altitude)];
    const std::vector<double>& T_column = rec.values[static_cast<std::size_t>(Quantity::temperature)];
    const auto qi = static_cast<std::size_t>(Quantity::speed);
    for (std::size_t r = w.first; r <= w.last; ++r) {
        Condition at;
        at.altitude_m = H[r];
        if (!isa_altitude_in_range(H[r]))
            throw InputError(rec.where(static_cast<std::size_t>(Quantity::altitude), r), "",
                             fmt::format("altitude {:g} m at t = {:g} s is outside the ISA (-5 km to 84 852 m): speed_is: cas "
                                         "needs the pressure altitude",
                                         H[r], rec.time_s[r]));
        const AtmosphereState isa = atmosphere_at(at);
        const double T = T_column.empty() ? isa.temperature_K + isa_offset_K : T_column[r];
        const TrueAirspeed tas = true_airspeed(V[r], isa.pressure_Pa, T);
        if (!(tas.mach < 1.0))
            throw InputError(rec.where(qi, r), "",
                             fmt::format("speed (column {}) {:g} m/s calibrated is Mach {:.3g} at t = {:g} s: the subsonic "
                                         "pitot formula of speed_is: cas needs M < 1",
                                         in_quotes(rec.column_names[qi]), V[r], tas.mach, rec.time_s[r]));
        V[r] = tas.speed_mps;
    }
}

std::optional<WindowTemperature> window_temperature(const Recording& rec, const Window& w, double isa_offset_K) {
    const std::vector<double>& H = rec.values[static_cast<std::size_t>(Quantity::altitude)];
    const std::vector<double>& T = rec.values[static_cast<std::size_t>(Quantity::temperature)];
    if (H.empty()) return std::nullopt;
    const auto mean = [&](const std::vector<double>& v) {
        double sum = 0.0;
        for (std::size_t r = w.first; r <= w.last; ++r) sum += v[r];
        return sum / static_cast<double>(w.samples());
    };
    WindowTemperature out;
    out.pressure_altitude_m = mean(H);
    if (!isa_altitude_in_range(out.pressure_altitude_m)) return std::nullopt;
    Condition at;
    at.altitude_m = out.pressure_altitude_m;
    out.isa_temperature_K = atmosphere_at(at).temperature_K;
    out.temperature_K = T.empty() ? out.isa_temperature_K + isa_offset_K : mean(T);
    return out;
}

std::optional<std::array<std::size_t, 2>> longest_band_run(const std::vector<double>& e, double band) {
    std::optional<std::array<std::size_t, 2>> best;
    std::deque<std::size_t> maxq, minq;
    std::size_t left = 0;
    for (std::size_t right = 0; right < e.size(); ++right) {
        if (!std::isfinite(e[right])) {
            maxq.clear();
            minq.clear();
            left = right + 1;
            continue;
        }
        while (!maxq.empty() && e[maxq.back()] <= e[right]) maxq.pop_back();
        maxq.push_back(right);
        while (!minq.empty() && e[minq.back()] >= e[right]) minq.pop_back();
        minq.push_back(right);
        while (e[maxq.front()] - e[minq.front()] > band) {
            ++left;
            while (maxq.front() < left) maxq.pop_front();
            while (minq.front() < left) minq.pop_front();
        }
        if (!best || right - left > (*best)[1] - (*best)[0]) best = std::array<std::size_t, 2>{left, right};
    }
    return best;
}

Window select_window(const FlightTestSpec& spec, const Recording& rec) {
    Window w;
    const std::vector<double>& t = rec.time_s;
    auto first_at_or_after = [&](double x) {
        return static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), x - 1e-9) - t.begin());
    };
    auto last_at_or_before = [&](double x) -> std::ptrdiff_t {
        return static_cast<std::ptrdiff_t>(std::upper_bound(t.begin(), t.end(), x + 1e-9) - t.begin()) - 1;
    };
    const std::string where = fmt::format("{} holds {:g} s to {:g} s", rec.file, t.front(), t.back());
    if (spec.window_s) {
        const auto [a, b] = *spec.window_s;
        if (a < t.front() - 1e-9 || b > t.back() + 1e-9)
            throw InputError(spec.window_where, "flight_test.window",
                             fmt::format("the window [{:g} s, {:g} s] is outside the data: {}", a, b, where));
        w.first = first_at_or_after(a);
        const std::ptrdiff_t last = last_at_or_before(b);
        w.last = last < 0 ? 0 : static_cast<std::size_t>(last);
    } else {
        const AutoWindow& aw = *spec.auto_window;
        std::size_t lo = 0, hi = t.size() - 1;
        if (aw.search_s) {
            lo = first_at_or_after((*aw.search_s)[0]);
            const std::ptrdiff_t h = last_at_or_before((*aw.search_s)[1]);
            if (lo >= t.size() || h < static_cast<std::ptrdiff_t>(lo))
                throw InputError(spec.window_where, "flight_test.window.auto.search",
                                 fmt::format("the search range holds no sample: {}", where));
            hi = static_cast<std::size_t>(h);
        }
        const std::vector<double>& e = rec.values[static_cast<std::size_t>(Quantity::elevator)];
        const std::vector<double> search(e.begin() + static_cast<std::ptrdiff_t>(lo), e.begin() + static_cast<std::ptrdiff_t>(hi) + 1);
        const auto run = longest_band_run(search, 2.0 * aw.tolerance_deg);
        if (!run)
            throw InputError(spec.window_where, "flight_test.window",
                             "window: auto found no elevator sample in the search range");
        const std::size_t i = lo + (*run)[0], j = lo + (*run)[1];
        w.automatic = true;
        w.run_start_s = t[i];
        w.run_end_s = t[j];
        const auto [mn, mx] = std::minmax_element(e.begin() + static_cast<std::ptrdiff_t>(i), e.begin() + static_cast<std::ptrdiff_t>(j) + 1);
        w.elevator_mid_deg = 0.5 * (*mn + *mx);
        w.elevator_range_deg = *mx - *mn;
        w.first = first_at_or_after(t[i] + aw.settle_s);
        const std::ptrdiff_t last = last_at_or_before(t[j] - aw.settle_s);
        w.last = last < 0 ? 0 : static_cast<std::size_t>(last);
        if (w.first >= t.size() || w.last < w.first)
            throw InputError(spec.window_where, "flight_test.window",
                             fmt::format("window: auto: the elevator is held only from {:g} s to {:g} s, shorter "
                                         "than twice settle ({:g} s)",
                                         t[i], t[j], aw.settle_s));
    }
    if (w.last < w.first || w.samples() < 20)
        throw InputError(spec.window_where, "flight_test.window",
                         fmt::format("the window holds {} samples; at least 20 are needed",
                                     w.last < w.first ? 0 : w.samples()));
    const std::string window_text = fmt::format("[{:g} s, {:g} s]", t[w.first], t[w.last]);
    for (std::size_t qi = 1; qi < quantity_count; ++qi) {
        if (rec.column_index[qi] == 0) continue;
        const std::vector<double>& v = rec.values[qi];
        const auto q = static_cast<Quantity>(qi);
        for (std::size_t r = w.first; r <= w.last; ++r) {
            const Location at = rec.where(qi, r);
            if (!std::isfinite(v[r]))
                throw InputError(at, "",
                                 fmt::format("{} (column {}) is missing at t = {:g} s, inside the window {}",
                                             quantity_names[qi], in_quotes(rec.column_names[qi]), t[r], window_text));
            const double x = v[r];
            const bool bad = (q == Quantity::speed && !(x > 0.0)) ||
                             ((q == Quantity::pitch || q == Quantity::alpha) && std::abs(x) > 90.0) ||
                             (q == Quantity::elevator && std::abs(x) > 60.0) ||
                             (q == Quantity::temperature && !(x >= 150.0 && x <= 350.0));
            if (bad)
                throw InputError(at, "",
                                 fmt::format("{} (column {}) is {:g} {} at t = {:g} s: not plausible (check "
                                             "flight_test.units.{})",
                                             quantity_names[qi], in_quotes(rec.column_names[qi]), x, si_unit_of(q),
                                             t[r], quantity_names[qi]));
        }
    }
    for (std::size_t qi = 1; qi < quantity_count; ++qi)
        for (std::size_t r = 0; r < rec.values[qi].size(); ++r)
            if ((r < w.first || r > w.last) && !std::isfinite(rec.values[qi][r])) ++w.missing_ignored;
    return w;
}

}  // namespace phugoid::io
