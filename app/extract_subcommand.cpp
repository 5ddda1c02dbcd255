// `mixsph extract WHAT RUN_DIR`: its options, each refused for the extractions it means
// nothing for; the extraction is extract's extract_command.
#include "app/option_scope.hpp"
#include "app/subcommand.hpp"
#include "extract/extract_command.hpp"
#include "io/text_list.hpp"

namespace mixsph::app {

namespace {

class ExtractSubcommand final : public Subcommand {
  public:
    explicit ExtractSubcommand(CLI::App& app)
        : Subcommand(app.add_subcommand(
              "extract", "numbers and pictures from a run's frames (docs/tools.md)")) {
        cli_->add_option("what", opt_.what, extract::extraction_names_text(" or "))
            ->required()
            ->check(CLI::IsMember(extract::extraction_names()));
        cli_->add_option("run_dir", opt_.run_dir, "run directory");
        cli_->add_flag("--follow-symlinks", opt_.follow_symlinks,
                       "read through symbolic links leading out of the run directory (or, with "
                       "--campaign, the campaign root)");
        const std::vector<std::string> csv_extractions = {"profile",       "runout",   "series",
                                                          "consolidation", "pressure", "probe"};
        const auto campaign = extract::campaign_extraction_names();
        scope_.only_for(cli_->add_option("--campaign", opt_.campaign,
                                         io::joined(campaign, ", ", ", ") +
                                             ": every case of this campaign manifest, its "
                                             "parameters as columns"),
                        campaign);
        scope_.only_for(
            cli_->add_option("--root", opt_.root,
                             "with --campaign: the campaign root given to jobs run --root"),
            campaign);
        scope_.only_for(cli_->add_option("--time", opt_.time,
                                         "frame nearest this time (default: last; pressure, "
                                         "probe: every frame)"),
                        {"profile", "runout", "field", "pressure", "probe"});
        scope_.only_for(cli_->add_flag("--json", opt_.json, "runout: as JSON"), {"runout"});
        scope_.only_for(
            cli_->add_option("--front-height", opt_.front_height,
                             "runout: the front where the deposit is this fraction of H_i deep "
                             "(default: dx deep)")
                ->check(CLI::Range(1e-6, 1.0)),
            {"runout"});
        scope_.only_for(cli_->add_option("--out", opt_.out, "write to this file instead of stdout"),
                        csv_extractions);
        scope_.only_for(cli_->add_option("--field", opt_.field,
                                         "field: which field to draw; probe: which to "
                                         "interpolate, NAME or PHASE/NAME (soil/velocity)"),
                        {"field", "probe"});
        scope_.only_for(cli_->add_option("--png", opt_.png, "field: the PNG to write"), {"field"});
        scope_.only_for(
            cli_->add_option("--box", opt_.box,
                             "pressure: x0,x1,y0,y1 in m (default: the initial column)"),
            {"pressure"});
        scope_.only_for(cli_->add_option("--relative-to", opt_.relative_to,
                                         "pressure: a reference box x0,x1,y0,y1, e.g. free water"),
                        {"pressure"});
        scope_.only_for(cli_->add_option("--points", opt_.points,
                                         "probe: the points x,y;x,y;... in m (quote the ;)"),
                        {"probe"});
        scope_.only_for(
            cli_->add_option("--line", opt_.line,
                             "probe: N points from (x0, y0) to (x1, y1): x0,y0,x1,y1,N"),
            {"probe"});
    }

    std::string missing_choice_hint() const override {
        if (!opt_.what.empty()) return {};
        return "mixsph extract: say what to extract: " + extract::extraction_names_text(" or ") +
               ", then the run directory (e.g. mixsph extract runout runs/NAME)";
    }
    std::string misuse() const override { return scope_.misuse(opt_.what); }
    int run() const override { return extract::extract_command(opt_); }

  private:
    extract::ExtractOptions opt_;
    OptionScope scope_; ///< which extractions each option means something for
};

} // namespace

std::unique_ptr<Subcommand> add_extract_subcommand(CLI::App& app) {
    return std::make_unique<ExtractSubcommand>(app);
}

} // namespace mixsph::app
