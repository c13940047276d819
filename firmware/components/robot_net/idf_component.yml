## Managed components, fetched by the IDF component manager on the first `idf.py build`.
dependencies:
  idf: ">=5.0"
  espressif/asio: ">=1.14.1"
