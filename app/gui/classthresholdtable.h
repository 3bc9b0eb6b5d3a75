#pragma once
// Per-class threshold overrides: one row per library class with a check box (override on/off) and the value
// in the classifier's display unit. Overrides are kept by class id across library edits.
#include <QTableWidget>

#include <map>
#include <optional>

#include "plugin/pluginmetadata.h"
#include "spectral/spectrallibrary.h"

namespace spectramap::gui {

class ClassThresholdTable : public QTableWidget {
    Q_OBJECT
  public:
    explicit ClassThresholdTable(QWidget* parent = nullptr);

    void setClasses(const SpectralLibrary& library);
    // The global threshold (natural unit): shown by the classes without a value of their own.
    void setGlobalThreshold(double natural);
    // The unit the values are shown in; values already set are kept in natural units.
    void setThresholdInfo(const std::optional<ThresholdInfo>& info, double defaultNatural);

    // Class id -> threshold in the classifier's natural unit, for checked rows only.
    std::map<int, double> overrides() const;
    // Sets (or clears, with nullopt) the override of one class, natural units.
    void setOverride(int classId, std::optional<double> natural);

  signals:
    void overridesChanged();

  private:
    void rebuild();

    std::vector<std::pair<int, QString>> classes_;  // id, name
    std::map<int, double> values_;                  // natural units, checked or not
    std::map<int, bool> enabled_;
    std::optional<ThresholdInfo> info_;
    double defaultNatural_ = 0;
    bool rebuilding_ = false;
};

}  // namespace spectramap::gui
