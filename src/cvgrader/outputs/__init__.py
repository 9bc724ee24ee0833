"""What people read: writers, the HTML report, class writers, sheets, previews, packages."""
