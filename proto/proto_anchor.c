/* Anchor for the generated DDS types: the static library argus_proto needs one source of its own.
 */
void argus_proto_anchor(void);
void argus_proto_anchor(void) {}
