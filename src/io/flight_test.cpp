// The flight_test: and simulate: sections of a case (io/flight_test.hpp): their keys, units and
// checks, located at the offending key.
#include "io/flight_test.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>

#include "core/constants.hpp"
#include "core/case.hpp"
#include "io/units.hpp"

namespace phugoid::io {
namespace {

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

}  // namespace phugoid::io
