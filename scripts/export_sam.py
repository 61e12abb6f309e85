#!/usr/bin/env python3
"""Exports a segment_anything checkpoint to the two TorchScript files `--segmenter sam` loads.

  export_sam.py --model-type vit_h --checkpoint sam_vit_h_4b8939.pth --out-dir models/

writes models/sam_vit_h_encoder.pt and models/sam_vit_h_decoder.pt:
- the encoder: forward(image [1, 3, S, S], normalised and padded as Sam.preprocess does) ->
  image embedding [1, 256, S/16, S/16], with the attributes image_size (S), mask_threshold,
  pixel_mean and pixel_std;
- the decoder (prompt encoder and mask decoder): forward(image embedding, point_coords [B, N, 2]
  in the resized image's pixels, point_labels [B, N]) -> (low-resolution mask logits
  [B, 3, S/4, S/4], predicted IoU [B, 3]), SAM's multimask output.

Run it where torch and segment_anything are installed (the C++ side needs neither). Tracing
records one batch size when a model's code turns sizes into numbers; the decoder is checked on
another batch size and, if it does not give the model's own outputs, exported as a loop over
prompts instead (slower, same results).
"""
import argparse
import os

import torch


class Encoder(torch.nn.Module):
    image_size: int
    mask_threshold: float

    def __init__(self, sam, traced):
        super().__init__()
        self.encoder = traced
        self.image_size = int(sam.image_encoder.img_size)
        self.mask_threshold = float(sam.mask_threshold)
        self.register_buffer("pixel_mean", sam.pixel_mean.detach().flatten().float().clone())
        self.register_buffer("pixel_std", sam.pixel_std.detach().flatten().float().clone())

    def forward(self, image: torch.Tensor) -> torch.Tensor:
        return self.encoder(image)


class PointDecoder(torch.nn.Module):
    """SAM's prompt encoder and mask decoder for point prompts, three masks per prompt."""

    def __init__(self, sam):
        super().__init__()
        self.prompt_encoder = sam.prompt_encoder
        self.mask_decoder = sam.mask_decoder

    def forward(self, image_embeddings, point_coords, point_labels):
        sparse, dense = self.prompt_encoder(points=(point_coords, point_labels), boxes=None,
                                            masks=None)
        return self.mask_decoder(image_embeddings=image_embeddings,
                                 image_pe=self.prompt_encoder.get_dense_pe(),
                                 sparse_prompt_embeddings=sparse,
                                 dense_prompt_embeddings=dense, multimask_output=True)[:2]


class LoopDecoder(torch.nn.Module):
    """A decoder traced for one prompt, run once per prompt."""

    def __init__(self, single):
        super().__init__()
        self.single = single

    def forward(self, image_embeddings: torch.Tensor, point_coords: torch.Tensor,
                point_labels: torch.Tensor):
        masks = []
        ious = []
        for i in range(point_coords.shape[0]):
            m, q = self.single(image_embeddings, point_coords[i:i + 1], point_labels[i:i + 1])
            masks.append(m)
            ious.append(q)
        return torch.cat(masks), torch.cat(ious)


def prompts(batch, size):
    g = torch.Generator().manual_seed(batch)
    return torch.rand(batch, 1, 2, generator=g) * size, torch.ones(batch, 1)


def same(a, b):
    return all(torch.allclose(x, y, atol=1e-4, rtol=1e-4) for x, y in zip(a, b))


def export(sam, encoder_path, decoder_path):
    """Writes both files for a segment_anything Sam (or a model with its interface)."""
    sam = sam.eval()
    size = int(sam.image_encoder.img_size)
    with torch.no_grad():
        image = torch.zeros(1, 3, size, size)
        traced_encoder = torch.jit.trace(sam.image_encoder, image)
        torch.jit.script(Encoder(sam, traced_encoder)).save(encoder_path)
        embedding = sam.image_encoder(image)
        decoder = PointDecoder(sam).eval()
        traced = torch.jit.trace(decoder, (embedding, *prompts(2, size)))
        check = (embedding, *prompts(3, size))
        if same(traced(*check), decoder(*check)):
            traced.save(decoder_path)
            return "batched"
        single = torch.jit.trace(decoder, (embedding, *prompts(1, size)))
        looped = torch.jit.script(LoopDecoder(single))
        if not same(looped(*check), decoder(*check)):
            raise SystemExit("the traced decoder does not give the model's outputs")
        looped.save(decoder_path)
        return "one prompt at a time"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--model-type", required=True, help="vit_h, vit_l or vit_b")
    parser.add_argument("--checkpoint", required=True, help="segment_anything .pth file")
    parser.add_argument("--out-dir", required=True)
    a = parser.parse_args()
    from segment_anything import sam_model_registry  # only needed here, not by the tests

    sam = sam_model_registry[a.model_type](checkpoint=a.checkpoint)
    os.makedirs(a.out_dir, exist_ok=True)
    encoder = os.path.join(a.out_dir, "sam_%s_encoder.pt" % a.model_type)
    decoder = os.path.join(a.out_dir, "sam_%s_decoder.pt" % a.model_type)
    how = export(sam, encoder, decoder)
    print("wrote %s and %s (decoder: %s)" % (encoder, decoder, how))


if __name__ == "__main__":
    main()
