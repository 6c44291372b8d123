# libs/catalog_store: what a pipeline step writes to the store (tracks, reports, events, residual
# history), shared by argusd and `argus detect --store`. The one place that knows both
# libs/pipeline and libs/store, so that neither depends on the other (DESIGN.md).
argus_add_library(catalog_store PUBLIC_DEPS argus::pipeline argus::store)
