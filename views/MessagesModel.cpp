#include "MessagesModel.h"

namespace apsida::views {

MessagesModel::MessagesModel(QObject* parent) : QAbstractTableModel(parent) {}

void MessagesModel::setMessages(std::vector<RunMessage> messages) {
    beginResetModel();
    messages_ = std::move(messages);
    endResetModel();
}

int MessagesModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(messages_.size());
}

int MessagesModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant MessagesModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= static_cast<int>(messages_.size()))
        return {};
    const RunMessage& m = messages_[static_cast<std::size_t>(index.row())];
    if (role == TimeRole)
        return m.time ? QVariant(*m.time) : QVariant();
    if (role == Qt::ToolTipRole)
        return m.text;
    if (role != Qt::DisplayRole)
        return {};
    switch (index.column()) {
        case Where:
            return m.where;
        case Time:
            return m.time ? QString::number(*m.time, 'f', 1) : QString();
        case Text:
            return m.text;
        default:
            return {};
    }
}

QVariant MessagesModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return QAbstractTableModel::headerData(section, orientation, role);
    switch (section) {
        case Where:
            return tr("Where");
        case Time:
            return tr("Time, s");
        case Text:
            return tr("Message");
        default:
            return {};
    }
}

}  // namespace apsida::views
