#pragma once
// Every warning of a run in one list: the reader's (a line of the log), the run's QC, the
// stations' and the continuous spans' flags, each with the time of the log it points at when
// there is one (a click takes the raw-log view there). A thin list model: the window builds the
// messages (app/desktop/RunMessages), so a richer warning (a kind code, the sample's time) only
// changes how they are made.

#include <QAbstractTableModel>
#include <QString>
#include <optional>
#include <vector>

namespace apsida::views {

struct RunMessage {
    QString where;               ///< "line 1234", "station 5", "span 2", "run"
    std::optional<double> time;  ///< [s] in the log, when it points at a moment
    QString text;
};

class MessagesModel : public QAbstractTableModel {
    Q_OBJECT
  public:
    enum Column { Where, Time, Text, ColumnCount };
    enum Role { TimeRole = Qt::UserRole + 1 };  ///< the time [s] or an invalid QVariant

    explicit MessagesModel(QObject* parent = nullptr);
    void setMessages(std::vector<RunMessage> messages);
    [[nodiscard]] const std::vector<RunMessage>& messages() const { return messages_; }

    [[nodiscard]] int rowCount(const QModelIndex& parent = {}) const override;
    [[nodiscard]] int columnCount(const QModelIndex& parent = {}) const override;
    [[nodiscard]] QVariant data(const QModelIndex& index, int role) const override;
    [[nodiscard]] QVariant headerData(int section, Qt::Orientation orientation,
                                      int role) const override;

  private:
    std::vector<RunMessage> messages_;
};

}  // namespace apsida::views
