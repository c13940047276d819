## Managed components of the ESP-IDF layer, fetched by the IDF component manager.
dependencies:
  idf: ">=5.0"
  espressif/led_strip: "^3.0.0"
  espressif/mdns: "^1.8.0"
