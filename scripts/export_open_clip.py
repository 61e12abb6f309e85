#!/usr/bin/env python3
"""Exports an open_clip model to the TorchScript archive `--retriever clip` loads.

  export_open_clip.py --model ViT-H-14 --pretrained open_clip_pytorch_model.bin --out vit_h_14.pt

The archive has OpenAI's interface: methods encode_image(image [N, 3, R, R]) and
encode_text(tokens [N, 77]), attributes input_resolution, context_length and vocab_size. Use it
with the byte-pair vocabulary open_clip ships (open_clip/bpe_simple_vocab_16e6.txt.gz), which is
CLIP's. OpenAI's own released archives (ViT-B-32.pt, ViT-L-14.pt, ...) need no export: they
load as they are. Run this where torch and open_clip are installed; both encoders are traced
and checked on another batch size against the model's own outputs.
"""
import argparse

import torch


def export(model, input_resolution, context_length, vocab_size, path):
    """Writes the archive of a model with encode_image and encode_text."""
    model = model.eval()
    # held as one-element tensors, as OpenAI's archives hold input_resolution
    for name, value in (("input_resolution", input_resolution),
                        ("context_length", context_length), ("vocab_size", vocab_size)):
        if hasattr(model, name) and name not in dict(model.named_buffers()):
            delattr(model, name)
        model.register_buffer(name, torch.tensor(value))
    with torch.no_grad():
        images = torch.randn(2, 3, input_resolution, input_resolution)
        tokens = torch.randint(1, vocab_size - 1, (2, context_length))
        traced = torch.jit.trace_module(
            model, {"encode_image": images[:1], "encode_text": tokens[:1]})
        for method, x in (("encode_image", images), ("encode_text", tokens)):
            if not torch.allclose(getattr(traced, method)(x), getattr(model, method)(x),
                                  atol=1e-4, rtol=1e-4):
                raise SystemExit("the traced %s does not give the model's outputs" % method)
        traced.save(path)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--model", required=True, help="open_clip model name, e.g. ViT-H-14")
    parser.add_argument("--pretrained", required=True, help="its weights file")
    parser.add_argument("--out", required=True)
    a = parser.parse_args()
    import open_clip  # only needed here, not by the tests

    model, _, _ = open_clip.create_model_and_transforms(a.model, pretrained=a.pretrained)
    size = model.visual.image_size
    size = size[0] if isinstance(size, (tuple, list)) else size
    context = getattr(model, "context_length", 77)
    vocab = getattr(model, "vocab_size", 49408)
    export(model, int(size), int(context), int(vocab), a.out)
    print("wrote %s (input %d, context %d, vocabulary %d)" % (a.out, size, context, vocab))


if __name__ == "__main__":
    main()
