"""The report: figures planned and numbered, the view model the templates present, Markdown and math, Jinja."""
