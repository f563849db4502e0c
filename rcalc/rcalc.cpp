#include "rcalc/rcalc.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

#include "cal/builder.h"
#include "cal/error.h"
#include "cal/program.h"
#include "rad/error.h"
#include "rad/options.h"
#include "rad/raypath.h"
#include "rcalc/format.h"

namespace rcalc {

namespace {

// A value of an option that takes one, or -1 (the parser's "malformed").
int takeOne(std::span<const std::string> words, const std::function<void(const std::string&)>& store) {
  if (words.size() < 2) return -1;
  store(words[1]);
  return 1;
}

std::optional<long> parseLong(const std::string& text) {
  if (!rad::isRadianceInt(text)) return std::nullopt;
  errno = 0;
  const long v = std::strtol(text.c_str(), nullptr, 10);
  if (errno != 0 || v < 0) return std::nullopt;
  return v;
}

}  // namespace

Options parseOptions(const std::vector<std::string>& argv) {
  Options o;
  rad::OptionParser parser("rcalc");
  const auto exact = [&](const std::string& name, std::function<int(std::span<const std::string>)> apply) {
    parser.add({name, rad::OptionForm::kExact, std::move(apply), {}});
  };
  const auto toggle = [&](const std::string& name, bool* target) {
    parser.add({name, rad::OptionForm::kToggle,
                [target](std::span<const std::string> words) {
                  const std::string_view rest = std::string_view(words[0]).substr(2);
                  if (rest.empty()) {
                    *target = !*target;
                  } else if (rest == "+" || rest == "1") {
                    *target = true;
                  } else if (rest == "-" || rest == "0") {
                    *target = false;
                  } else {
                    return -1;
                  }
                  return 0;
                },
                {}});
  };
  toggle("-b", &o.blanks_equal);
  toggle("-l", &o.ignore_eol);
  toggle("-w", &o.no_warnings);
  toggle("-u", &o.unbuffered);
  exact("-p", [&](std::span<const std::string>) {
    o.passive = 1;
    return 0;
  });
  exact("-P", [&](std::span<const std::string>) {
    o.passive = -1;
    return 0;
  });
  parser.add({"-t", rad::OptionForm::kGlued,
              [&](std::span<const std::string> words) {
                if (words[0].size() != 3) return -1;
                o.separator = words[0][2];
                return 0;
              },
              {}});
  exact("-s", [&](std::span<const std::string> w) {
    return takeOne(w, [&](const std::string& v) {
      const size_t eq = v.find('=');
      if (eq != std::string::npos) o.string_presets.emplace_back(v.substr(0, eq), v.substr(eq + 1));
    });
  });
  exact("-f", [&](std::span<const std::string> w) {
    return takeOne(w, [&](const std::string& v) { o.definitions.push_back({true, v}); });
  });
  exact("-e", [&](std::span<const std::string> w) {
    return takeOne(w, [&](const std::string& v) { o.definitions.push_back({false, v}); });
  });
  exact("-n", [&](std::span<const std::string>) {
    o.no_input = true;
    return 0;
  });
  exact("-i", [&](std::span<const std::string> w) {
    return takeOne(w, [&](const std::string& v) {
      o.input_type = 'a';
      o.binary_columns = 0;
      o.input_format = v;
    });
  });
  exact("-o", [&](std::span<const std::string> w) {
    return takeOne(w, [&](const std::string& v) {
      o.output_type = 'a';
      o.output_format = v;
    });
  });
  for (const auto& [name, target] : {std::pair<std::string, long*>{"-in", &o.input_limit}, {"-on", &o.output_limit}}) {
    long* t = target;
    exact(name, [t](std::span<const std::string> w) {
      if (w.size() < 2) return -1;
      const std::optional<long> v = parseLong(w[1]);
      if (!v) return -1;
      *t = *v;
      return 1;
    });
  }
  exact("-ia", [&](std::span<const std::string>) {
    o.input_type = 'a';
    o.binary_columns = 0;
    return 0;
  });
  exact("-oa", [&](std::span<const std::string>) {
    o.output_type = 'a';
    return 0;
  });
  for (const char type : {'d', 'D', 'f', 'F'}) {
    const std::string in_name = std::string("-i") + type;
    const auto binary_input = [&o, type](std::span<const std::string> words) {
      const std::string count = words[0].substr(3);
      int n = 1;
      if (!count.empty()) {
        const std::optional<long> v = parseLong(count);
        if (!v || *v < 1 || *v > 16384 / 8) return -1;
        n = static_cast<int>(*v);
      }
      o.input_type = type;
      o.binary_columns = n;
      return 0;
    };
    parser.add({in_name, rad::OptionForm::kExact, binary_input, {}});
    parser.add({in_name, rad::OptionForm::kGlued, binary_input, {}});
    exact(std::string("-o") + type, [&o, type](std::span<const std::string>) {
      o.output_type = type;
      return 0;
    });
  }
  const rad::ParsedCommandLine parsed = parser.parse(argv);
  if (parsed.request != rad::ParsedCommandLine::Request::kRun) {
    throw rad::FormatError(
        "Usage: rcalc [-b][-l][-n][-p|-P][-w][-u][-tS][-s svar=sval][-e expr][-f source][-i infmt][-o outfmt] "
        "[file]");
  }
  o.files = parsed.operands;
  return o;
}

namespace {

std::string readWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw rad::IoError(rad::FileLoc{path}, "cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw rad::IoError(rad::FileLoc{path}, "read error");
  return text.str();
}

// A format given inline (with a '$') or the name of a file holding it.
std::string formatText(const std::string& spec) {
  if (spec.find('$') != std::string::npos) return spec;
  std::string text = readWholeFile(spec);
  if (text.empty()) throw rad::FormatError(rad::FileLoc{spec}, "empty file");
  if (text.size() >= 16384 - 2) throw rad::FormatError(rad::FileLoc{spec}, "format too long");
  return text;
}

bool isSpace(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

// The calculator for one run: the program, its context and the current
// record.
class Calculator {
 public:
  Calculator(const Options& options, const Environment& environment, std::FILE* out)
      : o_(options), env_(environment), out_(out) {}

  void run(std::FILE* in) {
    build();
    if (o_.no_input) {
      if (!o_.files.empty()) throw rad::FormatError("file argument(s) incompatible with -n");
      newRecord();
      putOut();
      return;
    }
    if (o_.passive != 0 && (!input_fields_ || !output_fields_)) {
      throw rad::FormatError("options -p and -P require -i and -o formats");
    }
    if (o_.files.empty()) {
      execute(in, "<stdin>");
      return;
    }
    for (const std::string& file : o_.files) {
      std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(file.c_str(), "rb"), std::fclose);
      if (!f) throw rad::IoError(rad::FileLoc{file}, "cannot open");
      execute(f.get(), file);
    }
  }

 private:
  static rad::FormatError toFormatError(const cal::CalError& e) { return rad::FormatError(e.what()); }

  void build() {
    for (const auto& [name, value] : o_.string_presets) presets_[name] = value;
    cal::ProgramBuilder b;
    b.allowChannels();
    b.setLenientConstants(o_.no_input);
    recno_ = b.addHostVariable("recno");
    outno_ = b.addHostVariable("outno");
    in_ = b.addHostFunction("in", 1);
    if (o_.input_format) {
      input_fields_ = parseFormat(formatText(*o_.input_format), o_.ignore_eol);
      for (const Field& f : *input_fields_) {
        if (f.kind == Field::Kind::number && input_hosts_.count(f.text) == 0) {
          input_hosts_.emplace(f.text, b.addHostVariable(f.text));
        }
      }
    }
    const std::string search_path = rad::withToolchainLibrary(env_.raypath, env_.library);
    for (const Options::Definitions& d : o_.definitions) {
      if (!d.is_file) {
        b.addSource({"-e", d.text, ""}, false);
        continue;
      }
      const std::optional<std::string> path = rad::findOnRaypath(d.text, search_path);
      if (!path) throw rad::FormatError("cannot find file '" + d.text + "'");
      b.addSource({*path, readWholeFile(*path), ""}, false);
    }
    if (o_.output_format) {
      output_fields_ = parseFormat(formatText(*o_.output_format), o_.ignore_eol);
      for (const Field& f : *output_fields_) {
        if (f.kind == Field::Kind::number) output_expressions_.push_back(b.addExpression(f.text, "", "-o format"));
      }
    }
    cond_ = b.addVariableIfDefined("cond", "cond");
    try {
      program_ = std::make_unique<cal::Program>(std::move(b).build());
    } catch (const cal::CalError& e) {
      throw toFormatError(e);
    }
    if (program_->present(cond_) &&
        program_->definitions()[program_->variable("cond").index].is_constant) {
      throw rad::FormatError("cond: defined as constant");
    }
    context_ = std::make_unique<cal::Context>(*program_);
    hosts_.assign(program_->hostCount(), 0.0);
    context_->setChannels({this, [](const void* self, int n) {
                             return static_cast<const Calculator*>(self)->column(n);
                           }});
    context_->setHostFunction(in_, {this, [](const void* self, std::span<const double> a) {
                                      return static_cast<const Calculator*>(self)->inFunction(a[0]);
                                    }});
    if (!o_.no_warnings && env_.warn) {
      context_->setWarnings({&env_.warn, [](const void* warn, std::string_view message) {
                               (*static_cast<const std::function<void(std::string_view)>*>(warn))(message);
                             }});
    }
  }

  // in(n): column n, or for 0 the number of columns.
  double inFunction(double x) const {
    const int n = static_cast<int>(x + .5);
    if (n != 0) return column(n);
    if (o_.no_input || input_fields_) return 0;
    if (o_.binary_columns > 0) return o_.binary_columns;
    int count = 0;
    const char* cp = line_.c_str();
    const bool by_blanks = o_.blanks_equal && isSpace(o_.separator);
    while (*cp != '\0') {
      if (by_blanks) {
        while (isSpace(*cp)) ++cp;
        count += *cp != '\0';
        while (*cp != '\0' && !isSpace(*cp)) ++cp;
      } else {
        count += *cp != '\n';
        while (*cp != '\0' && *cp++ != o_.separator) {
        }
      }
    }
    return count;
  }

  // $n of the current record.
  double column(int n) const {
    if (o_.no_input || input_fields_) throw rad::FormatError("no column input");
    if (n < 1) throw rad::FormatError("illegal channel number");
    if (o_.binary_columns > 0) {
      if (n > o_.binary_columns) return 0.0;
      if (o_.input_type == 'd' || o_.input_type == 'D') {
        double v;
        std::memcpy(&v, binary_.data() + (n - 1) * sizeof(double), sizeof v);
        return v;
      }
      float v;
      std::memcpy(&v, binary_.data() + (n - 1) * sizeof(float), sizeof v);
      return v;
    }
    if (static_cast<size_t>(n) <= column_known_.size() && column_known_[n - 1] != 0) return column_values_[n - 1];
    const char* cp = line_.c_str();
    const bool by_blanks = o_.blanks_equal && isSpace(o_.separator);
    for (int i = 1; i < n; ++i) {
      if (by_blanks) {
        while (isSpace(*cp)) ++cp;
        while (*cp != '\0' && !isSpace(*cp)) ++cp;
      } else {
        while (*cp != '\0' && *cp++ != o_.separator) {
        }
      }
    }
    while (isSpace(*cp)) ++cp;
    const double v = std::atof(cp);
    if (static_cast<size_t>(n) > column_known_.size()) {
      column_known_.resize(n, 0);
      column_values_.resize(n, 0.0);
    }
    column_known_[n - 1] = 1;
    column_values_[n - 1] = v;
    return v;
  }

  // Reads a binary record; false at the end (a partial record is dropped).
  bool readBinary(std::FILE* in) {
    const size_t size = (o_.input_type == 'd' || o_.input_type == 'D') ? sizeof(double) : sizeof(float);
    binary_.resize(size * o_.binary_columns);
    if (std::fread(binary_.data(), size, o_.binary_columns, in) != static_cast<size_t>(o_.binary_columns)) {
      return false;
    }
    if (o_.input_type == 'D' || o_.input_type == 'F') {
      for (size_t i = 0; i < binary_.size(); i += size) std::reverse(binary_.begin() + i, binary_.begin() + i + size);
    }
    return true;
  }

  bool readLine(std::FILE* in) {
    line_.clear();
    int c;
    while ((c = std::getc(in)) != EOF) {
      line_.push_back(static_cast<char>(c));
      if (c == '\n') break;
    }
    return !line_.empty();
  }

  void newRecord() {
    column_known_.assign(column_known_.size(), 0);
    context_->setHosts(hosts_);
  }

  void execute(std::FILE* in, const std::string& name) {
    const bool conditional = program_->present(cond_);
    long records = 0;
    long outputs = 0;
    std::optional<FormattedInput> formatted;
    if (input_fields_) {
      formatted.emplace(in, *input_fields_, MatchOptions{o_.blanks_equal, o_.ignore_eol, o_.passive}, presets_,
                        out_);
      last_input_ = &formatted->strings();
    }
    const bool binary = o_.binary_columns > 0;
    while (formatted ? formatted->next() : binary ? readBinary(in) : readLine(in)) {
      ++records;
      hosts_[recno_.index] = static_cast<double>(records);
      hosts_[outno_.index] = static_cast<double>(outputs + 1);
      if (formatted) {
        for (const auto& [var, host] : input_hosts_) {
          const auto it = formatted->numbers().find(var);
          hosts_[host.index] = it == formatted->numbers().end() ? 0.0 : it->second;
        }
      }
      newRecord();
      const bool accepted = !conditional || evaluate(cond_) > 0.0;
      if (formatted) formatted->finish(accepted);
      if (accepted) {
        putOut();
        ++outputs;
      }
      if (o_.input_limit != 0 && records >= o_.input_limit) break;
      if (o_.output_limit != 0 && outputs >= o_.output_limit) break;
    }
    last_input_ = nullptr;
    if (std::ferror(in)) throw rad::IoError(rad::FileLoc{name}, "read error");
  }

  double evaluate(cal::ExpressionId e) {
    try {
      return cal::evaluate(*program_, *context_, e);
    } catch (const cal::CalError& error) {
      throw toFormatError(error);
    }
  }

  void putOut() {
    if (output_fields_) {
      std::vector<double> values;
      values.reserve(output_expressions_.size());
      for (const cal::ExpressionId e : output_expressions_) values.push_back(evaluate(e));
      writeRecord(out_, *output_fields_, values, last_input_ != nullptr ? *last_input_ : presets_, o_.blanks_equal);
    } else if (o_.output_type == 'a') {
      int column = 0;
      char text[64];
      for (const cal::Program::Output& output : program_->outputs()) {
        const double v = evaluate(output.expression);
        if (column == 0) column = 1;
        while (column < output.channel) {
          std::putc(o_.separator, out_);
          ++column;
        }
        const int n = std::snprintf(text, sizeof text, "%.9g", v);
        std::fwrite(text, 1, static_cast<size_t>(n), out_);
      }
      if (column != 0) std::putc('\n', out_);
    } else {
      int column = 0;
      const bool doubles = o_.output_type == 'd' || o_.output_type == 'D';
      const bool swap = o_.output_type == 'D' || o_.output_type == 'F';
      for (const cal::Program::Output& output : program_->outputs()) {
        const double v = evaluate(output.expression);
        while (++column < output.channel) putBinary(0.0, doubles, false);
        putBinary(v, doubles, swap);
      }
    }
    if (o_.unbuffered) std::fflush(out_);
  }

  void putBinary(double v, bool doubles, bool swap) {
    unsigned char bytes[sizeof(double)];
    size_t size;
    if (doubles) {
      std::memcpy(bytes, &v, sizeof v);
      size = sizeof v;
    } else {
      const auto f = static_cast<float>(v);
      std::memcpy(bytes, &f, sizeof f);
      size = sizeof f;
    }
    if (swap) std::reverse(bytes, bytes + size);
    std::fwrite(bytes, 1, size, out_);
  }

  const Options& o_;
  const Environment& env_;
  std::FILE* out_;
  std::unique_ptr<cal::Program> program_;
  std::unique_ptr<cal::Context> context_;
  cal::HostId recno_;
  cal::HostId outno_;
  cal::HostFunctionId in_;
  cal::ExpressionId cond_;
  std::vector<double> hosts_;
  std::optional<std::vector<Field>> input_fields_;
  std::optional<std::vector<Field>> output_fields_;
  std::map<std::string, cal::HostId> input_hosts_;
  std::vector<cal::ExpressionId> output_expressions_;
  std::map<std::string, std::string> presets_;  // -s
  // The strings of the record being written (-i), else presets_ alone.
  const std::map<std::string, std::string>* last_input_ = nullptr;
  std::string line_;
  std::vector<unsigned char> binary_;
  mutable std::vector<uint8_t> column_known_;
  mutable std::vector<double> column_values_;
};

}  // namespace

void run(const Options& options, const Environment& environment, std::FILE* in, std::FILE* out) {
  Calculator calculator(options, environment, out);
  calculator.run(in);
}

}  // namespace rcalc
